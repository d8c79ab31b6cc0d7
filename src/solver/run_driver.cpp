#include "solver/run_driver.hpp"

#include "core/execution_spaces.hpp"
#include "output/atomic_file.hpp"
#include "output/snapshot_writer.hpp"
#include "output/time_series_writer.hpp"
#include "output/xdmf.hpp"
#include "scene/particle_builder.hpp"
#include "scene/scene_description.hpp"
#include "solver/checkpoint.hpp"
#include "solver/contact_angle_series.hpp"
#include "solver/diagnostics.hpp"
#include "solver/progress.hpp"
#include "solver/start_from.hpp"
#include "solver/simulation.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <optional>
#include <ostream>
#include <sstream>

namespace capsph {

namespace fs = std::filesystem;

namespace {

RunInfo make_run_info(const Scene& scene, const RunOptions& options, int threads) {
  RunInfo info;
  info.scene_name = scene.name;
  info.scene_file = scene.file;
  info.scene_text = scene.text;
  info.parameters = describe_scene(scene);
  info.backend = backend_name(options.backend);
  info.threads = threads;
  info.command_line = options.command_line;
  return info;
}

// Samples at t = 0, every `interval` of simulated time, and at the end (interval 0: every step).
// `next` only ever grows by whole intervals, so a restarted run that restores it samples at
// the same steps as an uninterrupted one.
struct Cadence {
  double interval;
  double next = 0;
  bool due(double t) const { return interval <= 0 || t >= next - 1e-12 * std::fabs(next); }
  void advance(double t) {
    if (interval <= 0) return;
    while (next <= t + 1e-12 * std::fabs(t)) next += interval;
  }
};

// The snapshot files and their XDMF index, as SnapshotWriter writes them, but able to continue
// the numbering and the index of an interrupted run.
class SnapshotSeries {
 public:
  SnapshotSeries(fs::path output_dir, RunInfo info, const std::vector<SnapshotMark>& earlier)
      : output_dir_(std::move(output_dir)), info_(std::move(info)) {
    ensure_directory(output_dir_ / "snapshots");
    for (const SnapshotMark& m : earlier) add(earlier_record(m), m);
    // The index lists exactly the checkpoint's snapshots again (a run killed after its last
    // checkpoint may have listed later ones, which this run writes again, bit for bit).
    if (!records_.empty()) write_text_atomically(xdmf_path(), xdmf_text(records_, info_));
  }

  fs::path write(const ParticleState<Kokkos::HostSpace>& state, double time, long step) {
    const fs::path path = output_dir_ / next_file();
    XdmfSnapshot record = write_snapshot_file(path, state, time, step, info_);
    record.file = next_file();
    add(std::move(record), {time, step, static_cast<long>(state.size())});
    write_text_atomically(xdmf_path(), xdmf_text(records_, info_));
    return path;
  }

  std::size_t count() const { return records_.size(); }
  const std::vector<SnapshotMark>& marks() const { return marks_; }
  fs::path last_path() const { return records_.empty() ? fs::path() : output_dir_ / records_.back().file; }

 private:
  std::string next_file() const {
    char name[48];
    std::snprintf(name, sizeof name, "snapshots/snap_%06zu.h5", records_.size());
    return name;
  }
  fs::path xdmf_path() const { return output_dir_ / "particles.xmf"; }
  // The index entry of a snapshot written before: write_snapshot_file's record, whose datasets
  // follow from the field list alone.
  XdmfSnapshot earlier_record(const SnapshotMark& m) const {
    XdmfSnapshot r;
    r.file = next_file();
    r.time = m.time;
    r.step = m.step;
    r.particles = static_cast<std::size_t>(m.particles);
    r.coordinates = "/coordinates";
    r.vertices = "/vertices";
    ParticleState<Kokkos::HostSpace> fields;
    fields.for_each_field([&r](const char* name, const auto& view) {
      using T = typename std::decay_t<decltype(view)>::non_const_value_type;
      r.fields.push_back({name, "/fields/" + std::string(name), std::is_integral_v<T>});
    });
    return r;
  }
  void add(XdmfSnapshot record, const SnapshotMark& mark) {
    records_.push_back(std::move(record));
    marks_.push_back(mark);
  }

  fs::path output_dir_;
  RunInfo info_;
  std::vector<XdmfSnapshot> records_;
  std::vector<SnapshotMark> marks_;
};

std::string signal_name(int signal_number) {
  if (signal_number == SIGINT) return "SIGINT";
  if (signal_number == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal_number);
}

template <class ExecSpace>
RunResult run_on(const Scene& scene, const RunOptions& options, std::ostream& log) {
  using Clock = std::chrono::steady_clock;
  const fs::path out = options.output_dir;
  const fs::path checkpoint_file = checkpoint_path(out);
  const RunInfo info = make_run_info(scene, options, compat::concurrency<ExecSpace>());

  // `run` is the live checkpoint: its output part is kept up to date as files are written, its
  // state and solver part are taken from the simulation when a checkpoint is written.
  Checkpoint run;
  if (options.restart) {
    run = read_checkpoint(checkpoint_file);
    require_same_scene(run.scene, scene, checkpoint_file);
    if (run.output.series_columns != series_columns(scene))
      throw CheckpointError("cannot restart from '" + checkpoint_file.string() +
                            "': its time series has other columns than this capsph writes");
    log << "capsph: continuing from " << checkpoint_file.string() << " at step "
        << run.solver.steps << ", t = " << run.solver.time << " s\n";
  } else if (!options.start_from.empty()) {
    StartingPoint from = read_starting_point(options.start_from, scene);
    run.state = from.state;
    run.solver = from.clock;
    run.output.series_columns = series_columns(scene);
    run.output.next_checkpoint = from.clock.time + options.checkpoint_interval;
    log << "capsph: starting from " << options.start_from << " at step " << from.clock.steps
        << ", t = " << from.clock.time << " s\n";
  } else {
    run.state = build_particles(scene);
    run.output.series_columns = series_columns(scene);
    run.output.next_checkpoint = options.checkpoint_interval;
  }
  run.scene = checkpoint_scene(scene);
  OutputProgress& done = run.output;
  const long first_step = run.solver.steps;
  const double earlier_wall_time = done.wall_time;  // s, the sessions before this one

  SnapshotSeries snapshots(out, info, done.snapshots);
  TimeSeriesWriter series(out, info, done.series_columns);
  const std::size_t columns = done.series_columns.size();
  for (std::size_t k = 0; k < done.series_rows.size(); k += columns)
    series.add_row({done.series_rows.begin() + static_cast<std::ptrdiff_t>(k),
                    done.series_rows.begin() + static_cast<std::ptrdiff_t>(k + columns)});
  if (options.restart) series.flush();

  RunResult result;
  RunSummary& summary = result.summary;
  summary.particles = static_cast<long>(run.state.size());
  const auto start = Clock::now();
  auto session_seconds = [&start] {
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  std::optional<Simulation<ExecSpace>> sim;
  ProgressReporter progress(scene.end_time, log, options.log_is_terminal);

  const ContactAngleSeries angles(scene);
  Cadence snap{scene.snapshot_interval, done.next_snapshot}, row{scene.series_interval, done.next_row};
  if (scene.snapshot_interval <= 0) snap.interval = 1e300;  // first and last only
  Cadence checkpoint{options.checkpoint_interval, done.next_checkpoint};
  // Writes the rows and snapshots that are due; `final` forces both for the current step.
  auto sample = [&](bool final) {
    const bool want_row = (row.due(sim->time()) || final) && done.last_row_step != sim->steps();
    const bool want_snap =
        (snap.due(sim->time()) || final) && done.last_snapshot_step != sim->steps();
    if (!want_row && !want_snap) return;
    const auto host = sim->host_state();
    if (want_row) {
      const auto d = fluid_diagnostics(host, scene.materials);
      std::vector<double> values{sim->time(),    static_cast<double>(sim->steps()),
                                 sim->dt(),      d.kinetic_energy,
                                 d.momentum_x,   d.momentum_y,
                                 d.max_density_deviation};
      angles.append(host, values);
      series.add_row(values);
      done.series_rows.insert(done.series_rows.end(), values.begin(), values.end());
      row.advance(sim->time());
      done.last_row_step = sim->steps();
      series.flush_if_due(1000, 10.0);
    }
    if (want_snap) {
      snapshots.write(host, sim->time(), sim->steps());
      snap.advance(sim->time());
      done.last_snapshot_step = sim->steps();
    }
  };
  // The series is flushed first, so the files on disk agree with the checkpoint.
  auto write_run_checkpoint = [&] {
    series.flush();
    done.next_snapshot = snap.next;
    done.next_row = row.next;
    done.next_checkpoint = checkpoint.next;
    done.snapshots = snapshots.marks();
    done.wall_time = earlier_wall_time + session_seconds();
    run.state = sim->host_state();
    run.solver = sim->restart_point();
    write_checkpoint(checkpoint_file, run, info);
    result.checkpoint = checkpoint_file;
  };

  try {
    if (options.restart) {
      sim.emplace(scene, run.state, run.solver);  // the t = 0 sample was taken before
    } else if (!options.start_from.empty()) {
      sim.emplace(scene, run.state, run.solver);
      sample(true);
    } else {
      sim.emplace(scene, run.state);
      sample(true);
    }
    while (sim->time() < scene.end_time * (1 - 1e-12) &&
           (scene.max_steps < 0 || sim->steps() < scene.max_steps)) {
      // A stop request is honoured here, at the end of the previous step.
      if (options.stop_signal) result.signal = options.stop_signal();
      if (result.signal != 0) break;
      sim->limit_next_step(scene.end_time - sim->time());
      sim->step();
      sample(false);
      if (options.checkpoint_interval > 0 && checkpoint.due(sim->time())) {
        checkpoint.advance(sim->time());
        write_run_checkpoint();
      }
      if (options.progress) progress.update(sim->time(), sim->steps());
    }
    progress.finish();
    if (result.signal != 0) {
      log << "capsph: " << signal_name(result.signal) << " received, stopping after step "
          << sim->steps() << "\n";
      write_run_checkpoint();
      result.end = RunEnd::interrupted;
      std::ostringstream status;
      status << "interrupted by " << signal_name(result.signal) << " after step " << sim->steps()
             << ", t = " << sim->time() << " s; checkpoint " << checkpoint_file.string()
             << " (continue with: capsph run " << scene.file << " --restart " << out.string()
             << ")";
      summary.status = status.str();
    } else {
      sample(true);
      write_run_checkpoint();
      result.end = RunEnd::completed;
      summary.status = "completed";
    }
  } catch (const DivergenceError& e) {
    // The state is not valid any more: the snapshots written so far (the last good one) and the
    // last periodic checkpoint stay as they are.
    progress.finish();
    result.end = RunEnd::diverged;
    std::string status = std::string("failed: ") + e.what();
    if (!status.empty() && status.back() != '.') status += '.';
    if (snapshots.count() > 0) {
      const SnapshotMark& m = snapshots.marks().back();
      std::ostringstream kept;
      kept << " The last good snapshot is kept: " << snapshots.last_path().string() << " (step "
           << m.step << ", t = " << m.time << " s).";
      status += kept.str();
    } else {
      status += " No snapshot was written.";
    }
    summary.status = status;
  }
  series.flush();
  result.last_snapshot = snapshots.last_path();
  summary.steps = sim ? sim->steps() : run.solver.steps;
  summary.final_time = sim ? sim->time() : run.solver.time;
  const double session = session_seconds();
  summary.wall_time = earlier_wall_time + session;  // every session of the run
  summary.particle_steps_per_second =
      session > 0 ? summary.particles * static_cast<double>(summary.steps - first_step) / session
                  : 0;
  summary.warnings = sim ? sim->warnings() : run.solver.warnings;
  summary.neighbour_builds = sim ? sim->neighbour_builds() : 0;
  summary.end_time = iso8601_utc_now();
  write_run_record(out, info, summary);
  return result;
}

}  // namespace

RunResult run_scene(const Scene& scene, const RunOptions& options, std::ostream& log) {
  return with_execution_space(options.backend, [&](auto space) {
    return run_on<typename decltype(space)::type>(scene, options, log);
  });
}

void print_summary(const RunSummary& s, const std::string& output_dir, std::ostream& out) {
  out << "capsph: " << s.status << "\n"
      << "  particles           " << s.particles << "\n"
      << "  steps               " << s.steps << "\n"
      << "  simulated time      " << s.final_time << " s\n"
      << "  wall time           " << s.wall_time << " s\n"
      << "  particle-steps/s    " << s.particle_steps_per_second << "\n"
      << "  neighbour builds    " << s.neighbour_builds << "\n"
      << "  output              " << output_dir << "\n";
  if (!s.warnings.empty()) {
    out << "  warnings (" << s.warnings.size() << "):\n";
    for (const auto& w : s.warnings) out << "    - " << w << "\n";
  }
}

}  // namespace capsph
