#include "app/study_command.hpp"

#include "core/backend.hpp"
#include "output/atomic_file.hpp"
#include "output/run_info.hpp"
#include "scene/scene_description.hpp"
#include "scene/scene_reader.hpp"
#include "solver/signals.hpp"
#include "study/run_analysis.hpp"
#include "study/run_cache.hpp"
#include "study/run_launcher.hpp"
#include "study/study_plan.hpp"
#include "study/study_report.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <ostream>
#include <thread>

namespace capsph {

namespace fs = std::filesystem;

namespace {

// The figure script, found from this source file's place in the repository.
fs::path figure_script() {
  return fs::path(__FILE__).parent_path().parent_path().parent_path() / "scripts" /
         "figures_study.py";
}

int default_jobs(int threads) {
  const unsigned cores = std::thread::hardware_concurrency();
  const int jobs = cores > 0 ? static_cast<int>(cores) / std::max(1, threads) : 1;
  return std::max(1, jobs);
}

// Runs scripts/figures_study.py OUT with /usr/bin/python3 (Debian's matplotlib, h5py and numpy
// are visible only to it). A failure is reported, never fatal: the numbers are already written.
void make_figures(const fs::path& out, std::ostream& log) {
  const std::string python = "/usr/bin/python3";
  std::error_code ec;
  if (!fs::exists(python, ec) || !fs::exists(figure_script(), ec)) {
    log << "figures: skipped (" << python << " or " << figure_script().string() << " missing)\n";
    return;
  }
  const ChildJob job{"python3", {figure_script().string(), out.string()}, out / "figures.log"};
  const LaunchReport r = launch_children({job}, 1, python, nullptr, nullptr, nullptr);
  if (r.outcomes.front().succeeded())
    log << "figures: " << (out / "figures").string() << "\n";
  else
    log << "figures: FAILED (exit " << r.outcomes.front().exit_code << "), see "
        << job.log.string() << "\n";
}

}  // namespace

int study_command(const StudyArguments& args, const std::string& command_line, std::ostream& out) {
  const auto study_start = std::chrono::steady_clock::now();
  // Everything that can be wrong with the input is found here, before any file is written.
  StudyConfig config = read_study_file(args.study_file);
  if (args.threads > 0) config.threads = args.threads;
  const int jobs = args.jobs > 0 ? args.jobs
                   : config.jobs > 0 ? config.jobs
                                     : default_jobs(config.threads);
  const std::vector<StudyRun> runs = plan_study(config);
  const std::vector<std::string> warnings = study_protocol_warnings(config);
  std::vector<std::string> parameters;
  std::string scene_text, scene_name;
  for (const StudyRun& r : runs) {
    const Scene scene = read_scene(config.scene, r.overrides);
    parameters.push_back(describe_scene(scene));
    scene_text = scene.text;
    scene_name = scene.name;
  }
  const StudyRun relaxation = plan_relaxation(config);
  const std::string relax_parameters =
      describe_scene(read_scene(config.scene, relaxation.overrides));
  if (args.check) {
    out << "capsph study " << config.name << ": " << args.study_file << " and its "
        << runs.size() + 1 << " scenes read; runs (relax to t = " << config.relax << " s first):\n";
    for (const StudyRun& r : runs)
      out << "  " << r.name << ": " << (r.rest ? "at rest " : "moves ") << r.motion_start << "-"
          << r.motion_stop << " s, ends at " << r.end << " s\n";
    for (const std::string& w : warnings) out << "protocol: " << w << "\n";
    return 0;
  }
  const fs::path out_dir =
      args.out.empty() ? fs::path("output/study") / config.name : fs::path(args.out);
  const fs::path runs_dir = out_dir / "runs";
  ensure_directory(runs_dir);

  // The shared relaxation first, on every core the study may use; the other runs branch off it.
  const fs::path relax_dir = runs_dir / relaxation.name;
  bool relaxed_anew = false;
  if (!find_cached_run(relax_dir, scene_text, relax_parameters).reusable || args.force) {
    std::error_code ec;
    fs::remove_all(relax_dir, ec);
    ensure_directory(relax_dir);
    ChildJob job{relaxation.name,
                 {"run", config.scene, "--out", relax_dir.string(), "--quiet", "--threads",
                  std::to_string(config.threads * jobs)},
                 relax_dir / "log.txt"};
    if (!args.backend.empty()) job.arguments.insert(job.arguments.end(), {"--backend", args.backend});
    for (const std::string& o : relaxation.overrides)
      job.arguments.insert(job.arguments.end(), {"--set", o});
    out << "capsph study " << config.name << ": relaxing the scene to t = " << config.relax
        << " s (" << relax_dir.string() << ")\n" << std::flush;
    const LaunchReport r = launch_children({job}, 1, "", nullptr, nullptr,
                                           [] { return StopSignalHandler::pending() != 0; });
    const ChildOutcome& o = r.outcomes.front();
    if (const int signal = StopSignalHandler::pending()) return 128 + signal;
    if (!o.succeeded() || !find_cached_run(relax_dir, scene_text, relax_parameters).reusable) {
      out << "capsph study: the relaxation FAILED (exit " << o.exit_code << "), log "
          << (relax_dir / "log.txt").string() << "\n";
      return 1;
    }
    out << "  relaxed in " << static_cast<long>(o.wall_seconds + 0.5) << " s\n";
    relaxed_anew = true;
  }
  const RelaxedAngle relaxed =
      analyse_relaxation(read_series((relax_dir / "series.csv").string()), config);

  std::vector<StudyRunResult> results(runs.size());
  std::vector<ChildJob> jobs_to_run;
  std::vector<std::size_t> job_run;  // index into runs
  for (std::size_t i = 0; i < runs.size(); ++i) {
    StudyRunResult& res = results[i];
    res.run = runs[i];
    const fs::path dir = runs_dir / runs[i].name;
    res.log = (dir / "log.txt").string();
    const CachedRun cached = find_cached_run(dir, scene_text, parameters[i]);
    if (cached.reusable && !args.force && !relaxed_anew) {
      res.completed = res.reused = true;
      res.wall_seconds = cached.wall_time;
      continue;
    }
    // A stale or failed directory is replaced as a whole (old snapshots would mislead).
    std::error_code ec;
    fs::remove_all(dir, ec);
    ensure_directory(dir);
    ChildJob job{runs[i].name, {"run", config.scene, "--out", dir.string(), "--quiet",
                                "--threads", std::to_string(config.threads), "--start-from",
                                relax_dir.string()},
                 dir / "log.txt"};
    if (!args.backend.empty()) job.arguments.insert(job.arguments.end(), {"--backend", args.backend});
    for (const std::string& o : runs[i].overrides) job.arguments.insert(job.arguments.end(), {"--set", o});
    jobs_to_run.push_back(job);
    job_run.push_back(i);
  }

  out << "capsph study " << config.name << ": " << runs.size() << " runs, "
      << jobs_to_run.size() << " to run, " << jobs << " at once, output " << out_dir.string()
      << "\n";
  std::size_t done = 0;
  const LaunchReport report = launch_children(
      jobs_to_run, jobs, "",
      [&](const ChildJob& j) { out << "  started  " << j.name << "\n" << std::flush; },
      [&](const ChildOutcome& o) {
        ++done;
        out << "  [" << done << "/" << jobs_to_run.size() << "] " << o.name;
        if (o.succeeded())
          out << " done (" << static_cast<long>(o.wall_seconds + 0.5) << " s)\n";
        else if (!o.started)
          out << " FAILED: " << o.error << "\n";
        else
          out << " FAILED (exit " << o.exit_code << "), log " << (runs_dir / o.name / "log.txt").string() << "\n";
        out << std::flush;
      },
      [] { return StopSignalHandler::pending() != 0; });

  for (std::size_t k = 0; k < jobs_to_run.size(); ++k) {
    StudyRunResult& res = results[job_run[k]];
    const ChildOutcome& o = report.outcomes[k];
    res.exit_code = o.started ? o.exit_code : -1;
    if (!o.succeeded()) continue;
    const CachedRun record = find_cached_run(runs_dir / res.run.name, scene_text,
                                             parameters[job_run[k]]);
    res.completed = record.reusable;
    res.wall_seconds = record.reusable ? record.wall_time : o.wall_seconds;
    if (!record.reusable) res.exit_code = 1;  // exited 0 without a matching record: a failure
  }
  for (StudyRunResult& res : results) {
    if (!res.completed) continue;
    try {
      res.measured = analyse_run(read_series((runs_dir / res.run.name / "series.csv").string()),
                                 res.run, config);
      res.measured.theta_static = relaxed.theta.mean;  // the shared rest state's
    } catch (const SeriesError& e) {
      res.measured.note = e.what();
    }
  }

  const std::vector<StudyFit> fits = fit_study(results, config, relaxed);
  StudyTiming timing;
  timing.jobs = jobs;
  timing.max_parallel = report.max_parallel;
  timing.ran = static_cast<int>(jobs_to_run.size());
  timing.reused = static_cast<int>(runs.size() - jobs_to_run.size());
  timing.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - study_start).count();
  RunInfo info;
  info.scene_name = scene_name;
  info.scene_file = config.scene;
  info.scene_text = scene_text;
  info.parameters = "# study file: " + args.study_file + "\n" + describe_study(config);
  info.backend = args.backend.empty() ? backend_name(available_backends().front()) : args.backend;
  info.threads = config.threads;
  info.command_line = command_line;
  write_study_report(out_dir, results, fits, config, timing, info, warnings);
  out << study_summary(results, fits, config, timing, warnings);
  out << "written: " << (out_dir / "study.csv").string() << ", " << (out_dir / "fits.csv").string()
      << ", " << (out_dir / "summary.txt").string() << "\n";

  if (const int signal = StopSignalHandler::pending()) return 128 + signal;
  if (!args.no_figures) make_figures(out_dir, out);
  for (const StudyRunResult& r : results)
    if (!r.completed) return 1;
  return 0;
}

}  // namespace capsph
