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
#include "solver/liquid_region_series.hpp"
#include "solver/diagnostics.hpp"
#include "solver/progress.hpp"
#include "solver/start_from.hpp"
#include "solver/simulation.hpp"

#include <algorithm>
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
// `next` is always a whole multiple k * interval (not a running sum, whose rounding would drift
// from the requested times), so a restarted run that restores it samples at the same steps as
// an uninterrupted one. A time counts as reaching `next` within `slack` (a millionth of the
// coming step): a clock a hair short of an output time, from the rounding of many fixed steps,
// then samples there instead of landing with a sliver of a step.
struct Cadence {
  double interval;
  double next = 0;
  bool due(double t, double dt) const {
    return interval <= 0 || t >= next - std::max(1e-12 * std::fabs(next), slack(dt));
  }
  void advance(double t, double dt) {
    if (interval <= 0) return;
    while (next <= t + std::max(1e-12 * std::fabs(t), slack(dt)))
      next = interval * (std::floor(next / interval + 0.5) + 1);
  }
  static double slack(double dt) { return 1e-6 * dt; }
};

// The snapshot files and their XDMF index (SnapshotWriter), continuing the numbering and the
// index of an interrupted run, and the marks a checkpoint keeps of them.
class SnapshotSeries {
 public:
  SnapshotSeries(fs::path output_dir, RunInfo info, SnapshotLegend legend,
                 const std::vector<SnapshotMark>& earlier)
      : writer_(std::move(output_dir), std::move(info), std::move(legend)), marks_(earlier) {
    for (const SnapshotMark& m : earlier)
      writer_.add_written(m.time, m.step, static_cast<std::size_t>(m.particles));
    // The index lists exactly the checkpoint's snapshots again (a run killed after its last
    // checkpoint may have listed later ones, which this run writes again, bit for bit).
    if (!earlier.empty()) writer_.write_index();
  }

  fs::path write(const ParticleState<Kokkos::HostSpace>& state, double time, long step) {
    const fs::path path = writer_.write(state, time, step);
    marks_.push_back({time, step, static_cast<long>(state.size())});
    return path;
  }

  std::size_t count() const { return writer_.count(); }
  const std::vector<SnapshotMark>& marks() const { return marks_; }
  fs::path last_path() const {
    return writer_.snapshots().empty() ? fs::path()
                                       : writer_.output_dir() / writer_.snapshots().back().file;
  }

 private:
  SnapshotWriter writer_;
  std::vector<SnapshotMark> marks_;
};

SnapshotLegend snapshot_legend(const Scene& scene) {
  SnapshotLegend legend;
  for (const Material& m : scene.materials) legend.material.push_back(m.name);
  legend.group = scene.groups;
  return legend;
}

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
    log << "capsph: continuing from " << checkpoint_file.string() << " at step " << run.solver.steps
        << ", t = " << run.solver.time << " s\n";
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

  SnapshotSeries snapshots(out, info, snapshot_legend(scene), done.snapshots);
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
  const LiquidRegionSeries regions(scene);
  Cadence snap{scene.snapshot_interval, done.next_snapshot},
      row{scene.series_interval, done.next_row};
  if (scene.snapshot_interval <= 0) snap.interval = 1e300;  // first and last only
  Cadence checkpoint{options.checkpoint_interval, done.next_checkpoint};
  // Writes the rows and snapshots that are due; `final` forces both for the current step.
  auto sample = [&](bool final) {
    const bool want_row =
        (row.due(sim->time(), sim->dt()) || final) && done.last_row_step != sim->steps();
    const bool want_snap =
        (snap.due(sim->time(), sim->dt()) || final) && done.last_snapshot_step != sim->steps();
    if (!want_row && !want_snap) return;
    const auto host = sim->host_state();
    if (want_row) {
      const auto d = fluid_diagnostics(host, scene.materials);
      std::vector<double> values{sim->time(),
                                 static_cast<double>(sim->steps()),
                                 sim->dt(),
                                 d.kinetic_energy,
                                 d.momentum_x,
                                 d.momentum_y,
                                 d.max_density_deviation};
      angles.append(host, values);
      regions.append(host, values);
      series.add_row(values);
      done.series_rows.insert(done.series_rows.end(), values.begin(), values.end());
      row.advance(sim->time(), sim->dt());
      done.last_row_step = sim->steps();
      series.flush_if_due(1000, 10.0);
    }
    if (want_snap) {
      snapshots.write(host, sim->time(), sim->steps());
      snap.advance(sim->time(), sim->dt());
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
    if (options.restart || !options.start_from.empty())
      sim.emplace(scene, run.state, run.solver);
    else
      sim.emplace(scene, run.state);
    // The simulation holds its own copy of the state, and a checkpoint takes the state from it:
    // keeping the initial one would cost its 108 B per particle for the whole run (and add to
    // the peak while the first snapshot is written; docs/performance.md, Memory).
    run.state = ParticleState<Kokkos::HostSpace>();
    if (!options.restart) sample(true);  // a restart's t = 0 sample was taken before
    while (sim->time() < scene.end_time * (1 - 1e-12) &&
           (scene.max_steps < 0 || sim->steps() < scene.max_steps)) {
      // A stop request is honoured here, at the end of the previous step.
      if (options.stop_signal) result.signal = options.stop_signal();
      if (result.signal != 0) break;
      // The step before the end or the next snapshot time is shortened to land on it, so the
      // snapshots are at the requested times (docs/output_format.md); rows and checkpoints keep
      // the first step at or past their times.
      sim->limit_next_step(std::min(scene.end_time, snap.next) - sim->time());
      sim->step();
      sample(false);
      if (options.checkpoint_interval > 0 && checkpoint.due(sim->time(), sim->dt())) {
        checkpoint.advance(sim->time(), sim->dt());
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
      status << interrupted_status << " by " << signal_name(result.signal) << " after step "
             << sim->steps() << ", t = " << sim->time() << " s; checkpoint "
             << checkpoint_file.string() << " (continue with: capsph run " << scene.file
             << " --restart " << out.string() << ")";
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
