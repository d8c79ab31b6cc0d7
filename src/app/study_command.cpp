#include "app/study_command.hpp"

#include "app/share_path.hpp"
#include "app/study_distribution.hpp"
#include "app/study_ranks.hpp"
#include "calibration/scene_calibration.hpp"
#include "core/backend.hpp"
#include "output/atomic_file.hpp"
#include "output/run_info.hpp"
#include "scene/scene_description.hpp"
#include "scene/scene_reader.hpp"
#include "solver/checkpoint.hpp"
#include "solver/signals.hpp"
#include "study/run_analysis.hpp"
#include "study/run_cache.hpp"
#include "study/run_launcher.hpp"
#include "study/study_plan.hpp"
#include "study/study_report.hpp"

#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <iostream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace capsph {

namespace fs = std::filesystem;

namespace {

constexpr const char* figure_script = "scripts/figures_study.py";  // in the share directory

// The cores this process may use (its affinity: under mpirun a rank is often bound to its
// share of a node), over the threads per run.
int default_jobs(int threads) {
  cpu_set_t set;
  CPU_ZERO(&set);
  const int cores = sched_getaffinity(0, sizeof set, &set) == 0
                        ? CPU_COUNT(&set)
                        : static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, cores / std::max(1, threads));
}

int exit_code_of(const std::exception& e) {
  const bool bad_input = dynamic_cast<const SceneError*>(&e) ||
                         dynamic_cast<const CheckpointError*>(&e) ||
                         dynamic_cast<const std::invalid_argument*>(&e);
  return bad_input ? 2 : 1;
}

// Runs scripts/figures_study.py OUT with /usr/bin/python3 (Debian's matplotlib, h5py and numpy
// are visible only to it). A failure is reported, never fatal: the numbers are already written.
void make_figures(const fs::path& out, std::ostream& log) {
  const std::string python = "/usr/bin/python3";
  const fs::path script = shared_file(figure_script);
  std::error_code ec;
  if (!fs::exists(python, ec) || script.empty()) {
    log << "figures: skipped (" << python << " or " << figure_script << " next to the program "
        << "missing: share directory '" << share_directory().string() << "')\n";
    return;
  }
  const ChildJob job{"python3", {script.string(), out.string()}, out / "figures.log"};
  const LaunchReport r = launch_children({job}, 1, python, nullptr, nullptr, nullptr);
  if (r.outcomes.front().succeeded())
    log << "figures: " << (out / "figures").string() << "\n";
  else
    log << "figures: FAILED (exit " << r.outcomes.front().exit_code << "), see " << job.log.string()
        << "\n";
}

// Everything that can be wrong with the input, found on every rank before any file is written.
struct StudyInputs {
  StudyConfig config;
  std::vector<StudyRun> runs;
  std::vector<std::string> warnings;    // of the study protocol
  std::vector<std::string> parameters;  // each run's resolved parameters, as it will record them
  std::string scene_text, scene_name;
  StudyRun relaxation;
  std::string relax_parameters;
};

StudyInputs read_inputs(const StudyArguments& args) {
  StudyInputs in;
  in.config = read_study_file(args.study_file);
  if (args.threads > 0) in.config.threads = args.threads;
  in.runs = plan_study(in.config);
  in.warnings = study_protocol_warnings(in.config);
  for (const StudyRun& r : in.runs) {
    const Scene scene = read_calibrated_scene(in.config.scene, r.overrides);
    in.parameters.push_back(describe_scene(scene));
    in.scene_text = scene.text;
    in.scene_name = scene.name;
  }
  in.relaxation = plan_relaxation(in.config);
  in.relax_parameters =
      describe_scene(read_calibrated_scene(in.config.scene, in.relaxation.overrides));
  return in;
}

// A `capsph run` child of the study's scene with the run's overrides; with `resume`, the one
// that continues the interrupted run in `dir` from its checkpoint (run_cache.hpp).
ChildJob run_job(const StudyArguments& args, const StudyInputs& in, const StudyRun& run,
                 const fs::path& dir, int threads, const fs::path& start_from,
                 bool resume = false) {
  ChildJob job{run.name,
               {"run", in.config.scene, resume ? "--restart" : "--out", dir.string(), "--quiet",
                "--threads", std::to_string(threads)},
               dir / (resume ? "log_resumed.txt" : "log.txt")};
  auto add = [&job](std::initializer_list<std::string> words) {
    job.arguments.insert(job.arguments.end(), words);
  };
  if (!start_from.empty() && !resume) add({"--start-from", start_from.string()});
  if (!args.backend.empty()) add({"--backend", args.backend});
  for (const std::string& o : run.overrides) add({"--set", o});
  return job;
}

// Rank 0's part before the runs: the shared relaxation (unless its directory holds it), on every
// core of this process, then which runs to run (the others are reused), their directories
// cleared, except those of runs a signal interrupted, which continue from their checkpoints.
// Returns "run I rJ ..." (indices into the plan, r: continued), or "stop CODE" when the study
// ends here.
std::string prepare(const StudyArguments& args, const StudyInputs& in, int jobs,
                    const fs::path& runs_dir, std::ostream& out) {
  const StudyConfig& config = in.config;
  ensure_directory(runs_dir);
  const fs::path relax_dir = runs_dir / in.relaxation.name;
  bool relaxed_anew = false;
  const CachedRun relax = find_cached_run(relax_dir, in.scene_text, in.relax_parameters);
  if (!relax.reusable || args.force) {
    const bool resume = relax.resumable && !args.force;
    std::error_code ec;
    if (!resume) fs::remove_all(relax_dir, ec);
    ensure_directory(relax_dir);
    const ChildJob job =
        run_job(args, in, in.relaxation, relax_dir, config.threads * jobs, {}, resume);
    out << "capsph study " << config.name << ": "
        << (resume ? "continuing the interrupted relaxation" : "relaxing the scene")
        << " to t = " << config.relax << " s (" << relax_dir.string() << ")\n"
        << std::flush;
    const LaunchReport r = launch_children({job}, 1, "", nullptr, nullptr,
                                           [] { return StopSignalHandler::pending() != 0; });
    const ChildOutcome& o = r.outcomes.front();
    if (const int signal = StopSignalHandler::pending())
      return "stop " + std::to_string(128 + signal);
    if (!o.succeeded() ||
        !find_cached_run(relax_dir, in.scene_text, in.relax_parameters).reusable) {
      out << "capsph study: the relaxation FAILED (exit " << o.exit_code << "), log "
          << (relax_dir / "log.txt").string() << "\n";
      return "stop 1";
    }
    out << "  relaxed in " << static_cast<long>(o.wall_seconds + 0.5) << " s\n";
    relaxed_anew = true;
  }
  std::string decision = "run";
  for (std::size_t i = 0; i < in.runs.size(); ++i) {
    const fs::path dir = runs_dir / in.runs[i].name;
    const CachedRun cached = find_cached_run(dir, in.scene_text, in.parameters[i]);
    const bool keep = !args.force && !relaxed_anew;
    if (cached.reusable && keep) continue;
    if (cached.resumable && keep) {
      decision += " r" + std::to_string(i);
      continue;
    }
    // A stale or failed directory is replaced as a whole (old snapshots would mislead).
    std::error_code ec;
    fs::remove_all(dir, ec);
    ensure_directory(dir);
    decision += " " + std::to_string(i);
  }
  return decision;
}

int run_study(const StudyRanks& ranks, const StudyArguments& args, const std::string& command_line,
              std::ostream& out, bool& communicating) {
  const auto study_start = std::chrono::steady_clock::now();
  const StudyInputs in = read_inputs(args);
  const StudyConfig& config = in.config;
  const std::vector<StudyRun>& runs = in.runs;
  const std::string& scene_text = in.scene_text;
  const int jobs = args.jobs > 0     ? args.jobs
                   : config.jobs > 0 ? config.jobs
                                     : default_jobs(config.threads);
  if (args.check) {
    if (!ranks.root()) return 0;
    out << "capsph study " << config.name << ": " << args.study_file << " and its "
        << runs.size() + 1 << " scenes read; runs (relax to t = " << config.relax << " s first):\n";
    for (const StudyRun& r : runs)
      out << "  " << r.name << ": " << (r.rest ? "at rest " : "moves ") << r.motion_start << "-"
          << r.motion_stop << " s, ends at " << r.end << " s\n";
    for (const std::string& w : in.warnings) out << "protocol: " << w << "\n";
    return 0;
  }
  communicating = true;
  const fs::path out_dir =
      args.out.empty() ? fs::path("output/study") / config.name : fs::path(args.out);
  const fs::path runs_dir = out_dir / "runs";
  const fs::path relax_dir = runs_dir / in.relaxation.name;

  // Rank 0 relaxes and decides; every rank then runs its share of the same list.
  std::istringstream decision(
      ranks.broadcast(ranks.root() ? prepare(args, in, jobs, runs_dir, out) : std::string()));
  std::string word;
  decision >> word;
  if (word == "stop") {
    int code = 1;
    decision >> code;
    return code;
  }
  std::vector<std::size_t> job_run;  // index into runs
  std::vector<ChildJob> jobs_to_run;
  std::vector<double> costs;  // simulated seconds after the relaxation
  int resumed = 0;
  for (std::string token; decision >> token;) {
    const bool resume = token.front() == 'r';
    const std::size_t i = std::stoul(resume ? token.substr(1) : token);
    job_run.push_back(i);
    jobs_to_run.push_back(
        run_job(args, in, runs[i], runs_dir / runs[i].name, config.threads, relax_dir, resume));
    costs.push_back(runs[i].end - in.relaxation.end);
    resumed += resume ? 1 : 0;
  }
  if (ranks.root())
    out << "capsph study " << config.name << ": " << runs.size() << " runs, " << jobs_to_run.size()
        << " to run" << (resumed > 0 ? " (" + std::to_string(resumed) + " continued)" : "") << ", "
        << jobs << " at once"
        << (ranks.size() > 1 ? " on each of " + std::to_string(ranks.size()) + " ranks" : "")
        << ", output " << out_dir.string() << "\n"
        << std::flush;
  const DistributedReport report = run_distributed(
      ranks, jobs_to_run, costs, jobs, out, [] { return StopSignalHandler::pending() != 0; });
  if (!ranks.root()) return std::stoi(ranks.broadcast({}));  // rank 0's exit code

  const RelaxedAngle relaxed =
      analyse_relaxation(read_series((relax_dir / "series.csv").string()), config);
  std::vector<StudyRunResult> results(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    StudyRunResult& res = results[i];
    res.run = runs[i];
    res.log = (runs_dir / runs[i].name / "log.txt").string();
    if (std::find(job_run.begin(), job_run.end(), i) != job_run.end()) continue;
    const CachedRun cached = find_cached_run(runs_dir / runs[i].name, scene_text, in.parameters[i]);
    res.completed = res.reused = true;
    res.wall_seconds = cached.wall_time;
  }
  const std::vector<std::string>& parameters = in.parameters;
  for (std::size_t k = 0; k < report.outcomes.size(); ++k) {
    const DistributedOutcome& d = report.outcomes[k];
    if (ranks.size() > 1 && !d.outcome.succeeded())
      out << "  " << d.outcome.name << " FAILED on rank " << d.rank << " (" << d.host << "): "
          << (d.outcome.started         ? "exit " + std::to_string(d.outcome.exit_code)
              : d.outcome.error.empty() ? std::string("not started (stopped)")
                                        : d.outcome.error)
          << ", log " << jobs_to_run[k].log.string() << "\n";
  }
  for (std::size_t k = 0; k < jobs_to_run.size(); ++k) {
    StudyRunResult& res = results[job_run[k]];
    const ChildOutcome& o = report.outcomes[k].outcome;
    res.exit_code = o.started ? o.exit_code : -1;
    if (!o.succeeded()) continue;
    const CachedRun record =
        find_cached_run(runs_dir / res.run.name, scene_text, parameters[job_run[k]]);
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

  // The rest branch's drift over every moving run's theta window (run_analysis.hpp: creep).
  for (const StudyRunResult& rest : results) {
    if (!rest.run.rest || !rest.measured.measured) continue;
    const SeriesTable rest_series = read_series((runs_dir / rest.run.name / "series.csv").string());
    for (StudyRunResult& res : results)
      if (res.measured.measured && !res.run.rest &&
          rest_branch_serves(config, rest.run, res.run.interfacial)) {
        const double drift = mean_probe_angle(rest_series, config.probes, res.measured.theta.begin,
                                              res.measured.theta.end);
        if (std::isfinite(drift)) res.measured.creep = drift - relaxed.theta.mean;
      }
  }
  const std::vector<StudyFit> fits = fit_study(results, config, relaxed);
  StudyTiming timing;
  timing.jobs = jobs * ranks.size();
  timing.max_parallel = report.max_parallel;
  timing.ran = static_cast<int>(jobs_to_run.size());
  timing.reused = static_cast<int>(runs.size() - jobs_to_run.size());
  timing.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - study_start).count();
  RunInfo info;
  info.scene_name = in.scene_name;
  info.scene_file = config.scene;
  info.scene_text = scene_text;
  info.parameters = "# study file: " + args.study_file + "\n" + describe_study(config);
  info.backend = args.backend.empty() ? backend_name(available_backends().front()) : args.backend;
  info.threads = config.threads;
  info.command_line = command_line;
  write_study_report(out_dir, results, fits, config, timing, info, in.warnings);
  out << study_summary(results, fits, config, timing, in.warnings);
  out << "written: " << (out_dir / "study.csv").string() << ", " << (out_dir / "fits.csv").string()
      << ", " << (out_dir / "summary.txt").string() << "\n";

  int code = 0;
  for (const StudyRunResult& r : results)
    if (!r.completed) code = 1;
  if (const int signal = StopSignalHandler::pending())
    code = 128 + signal;
  else if (!args.no_figures)
    make_figures(out_dir, out);
  ranks.broadcast(std::to_string(code));
  return code;
}

}  // namespace

int study_command(const StudyArguments& args, const std::string& command_line, std::ostream& out) {
  const StudyRanks ranks;
  bool communicating = false;
  try {
    return run_study(ranks, args, command_line, out, communicating);
  } catch (const std::exception& e) {
    if (ranks.size() == 1) throw;
    // An error in the input is found by every rank alike, before they talk: rank 0 reports it,
    // the others end quietly with the same code. Later, a rank that fails cannot be waited
    // for: it reports itself and ends every rank.
    if (!communicating) {
      if (ranks.root()) throw;
      return exit_code_of(e);
    }
    std::cerr << "capsph: error on rank " << ranks.rank() << " (" << ranks.host()
              << "): " << e.what() << "\n"
              << std::flush;
    ranks.abort(exit_code_of(e));
  }
}

}  // namespace capsph
