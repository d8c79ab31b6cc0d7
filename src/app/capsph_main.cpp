// capsph: the command-line program.
//
//   capsph run SCENE [--out DIR] [--set key=value ...] [--backend cuda|openmp|serial] [--threads N]
//              [--checkpoint-every SECONDS] [--restart DIR | --start-from CHECKPOINT]
//   capsph calibrate SCENE [--radii R1,R2,...] [--set ...] [--out FILE] [--force]
//                    [--contact-angle [--ratios R1,R2,...] [--branch advancing|receding|both]]
//   capsph study STUDY_FILE [--out DIR] [--jobs N] [--threads N] [--force] [--no-figures] [--check]
//   capsph choose QUANTITY --error E [--table FILE] | capsph choose --list
//   capsph --version | --backends | --help
//
// Exit codes: 0 success; 1 run-time failure (output, set-up); 2 bad input (command line,
// scene file, a checkpoint that cannot be used); 3 the simulation diverged (diagnosis printed,
// last good snapshot kept); 130 / 143 stopped by SIGINT / SIGTERM (checkpoint written at the end
// of the current step; docs/reliability.md).
#include "app/calibrate_command.hpp"
#include "app/choose_command.hpp"
#include "app/study_command.hpp"
#include "app/study_ranks.hpp"
#include "calibration/scene_calibration.hpp"
#include "core/backend.hpp"
#include "core/kokkos_compat.hpp"
#include "core/physics_revision.hpp"
#include "core/version.hpp"
#include "output/run_info.hpp"
#include "scene/scene_reader.hpp"
#include "solver/checkpoint.hpp"
#include "solver/run_driver.hpp"
#include "solver/signals.hpp"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace {

enum ExitCode { success = 0, runtime_failure = 1, bad_input = 2, diverged = 3 };
// A run stopped by a signal exits with 128 + the signal number, as a shell reports a process
// the signal killed: 130 for SIGINT, 143 for SIGTERM.
constexpr int stopped_by_signal_base = 128;

const char* exit_code_text =
    "Exit codes:\n"
    "  0    the run completed\n"
    "  1    run-time failure (output cannot be written, set-up failed)\n"
    "  2    bad input: command line, scene file, or a checkpoint that cannot be used\n"
    "  3    the simulation diverged: diagnosis printed, last good snapshot kept\n"
    "  130  stopped by SIGINT (Ctrl-C), 143 stopped by SIGTERM: the run finishes its current\n"
    "       step, writes DIR/checkpoint.h5 and exits; `capsph run SCENE --restart DIR`\n"
    "       continues it bit for bit (docs/reliability.md)";

std::string version_text() {
  return std::string("capsph ") + capsph::version_string() + " (" + capsph::git_description() +
         ", Kokkos " + capsph::compat::kokkos_version_string() +
         ", backends: " + capsph::available_backends_text() + ")\nphysics revision " +
         std::to_string(capsph::physics_revision) + " (src/core/physics_revision.hpp)\n" +
         capsph::mpi_description();
}

// What --backend accepts in this build; the first is the default.
std::string backend_help() {
  return "Kokkos backend: " + capsph::available_backends_text() +
         " (default: " + capsph::backend_name(capsph::available_backends().front()) + ")";
}

// Kokkos for the duration of a command; finalised on every exit path, exceptions included.
struct KokkosSession {
  explicit KokkosSession(int threads) {
    // Pin threads unless the user chose otherwise (also silences Kokkos' warning about it).
    setenv("OMP_PROC_BIND", "spread", 0);
    setenv("OMP_PLACES", "threads", 0);
    capsph::compat::initialize_kokkos(threads);
  }
  ~KokkosSession() {
    if (Kokkos::is_initialized()) Kokkos::finalize();
  }
  KokkosSession(const KokkosSession&) = delete;
  KokkosSession& operator=(const KokkosSession&) = delete;
};

struct RunArguments {
  std::string scene;
  std::string out;
  std::vector<std::string> overrides;
  std::string backend;
  int threads = 0;
  bool quiet = false;
  double checkpoint_every = 0;
  std::string restart;
  std::string start_from;
};

// --restart DIR continues the run in DIR; --out may name the same directory, no other.
std::string output_directory(const RunArguments& args, const capsph::Scene& scene) {
  if (args.restart.empty())
    return args.out.empty() ? "output/" + (scene.name.empty() ? "run" : scene.name) : args.out;
  namespace fs = std::filesystem;
  std::error_code ec1, ec2;
  if (!args.out.empty() &&
      fs::weakly_canonical(args.out, ec1) != fs::weakly_canonical(args.restart, ec2))
    throw std::invalid_argument("--out '" + args.out + "' and --restart '" + args.restart +
                                "' differ: a restart continues in the output directory of the "
                                "run it restarts (omit --out)");
  return args.restart;
}

int run_command(const RunArguments& args, const std::string& command_line) {
  capsph::Backend backend = capsph::available_backends().front();
  if (!args.backend.empty()) backend = capsph::parse_backend(args.backend);
  const capsph::Scene scene = capsph::read_calibrated_scene(args.scene, args.overrides);
  capsph::RunOptions options;
  options.output_dir = output_directory(args, scene);
  options.backend = backend;
  options.command_line = command_line;
  options.progress = !args.quiet;
  options.log_is_terminal = isatty(STDERR_FILENO);
  // --checkpoint-every overrides the scene's output.checkpoint_interval.
  options.checkpoint_interval =
      args.checkpoint_every > 0 ? args.checkpoint_every : scene.checkpoint_interval;
  options.restart = !args.restart.empty();
  options.start_from = args.start_from;
  options.stop_signal = [] { return capsph::StopSignalHandler::pending(); };
  KokkosSession kokkos(args.threads);
  const capsph::RunResult result = capsph::run_scene(scene, options, std::cerr);
  capsph::print_summary(result.summary, options.output_dir, std::cout);
  switch (result.end) {
    case capsph::RunEnd::completed:
      return success;
    case capsph::RunEnd::diverged:
      return diverged;
    case capsph::RunEnd::interrupted:
      return stopped_by_signal_base + result.signal;
  }
  return runtime_failure;
}

}  // namespace

int main(int argc, char** argv) {
  // First, so a SIGINT or SIGTERM at any later moment stops the run cleanly, with a checkpoint;
  // never uninstalled, so a signal during the exit cannot kill the process either.
  try {
    capsph::StopSignalHandler::install_for_process();
  } catch (const std::exception& e) {
    std::cerr << "capsph: error: " << e.what() << "\n";
    return runtime_failure;
  }
  CLI::App app{"capsph: capillary and wetting physics with smoothed particle hydrodynamics"};
  app.footer(exit_code_text);
  app.set_version_flag("--version", version_text());
  app.add_flag_callback(
      "--backends",
      [] {
        for (capsph::Backend b : capsph::available_backends())
          std::cout << capsph::backend_name(b) << "\n";
        throw CLI::Success();
      },
      "list the backends of this build, one a line, the default first");
  app.require_subcommand(1);

  RunArguments run;
  CLI::App* run_cmd = app.add_subcommand("run", "run a scene file to its end time");
  run_cmd->add_option("scene", run.scene, "scene file (TOML, see docs/scene_reference.md)")
      ->required();
  run_cmd->add_option("--out", run.out, "output directory (default: output/<scene name>)");
  run_cmd->add_option("--set", run.overrides, "override a scene key: --set time.end=0.5")
      ->take_all();
  run_cmd->add_option("--backend", run.backend, backend_help());
  run_cmd->add_option("--threads", run.threads, "OpenMP threads (default: OMP_NUM_THREADS)")
      ->check(CLI::NonNegativeNumber);
  run_cmd->add_flag("--quiet", run.quiet, "no progress line");
  run_cmd
      ->add_option("--checkpoint-every", run.checkpoint_every,
                   "write DIR/checkpoint.h5 every SECONDS of simulated time (default: only at "
                   "the end and when stopped by SIGINT or SIGTERM)")
      ->check(CLI::NonNegativeNumber)
      ->type_name("SECONDS");
  run_cmd
      ->add_option("--restart", run.restart,
                   "continue the run in DIR from DIR/checkpoint.h5 (same scene and --set "
                   "overrides), reproducing the uninterrupted run bit for bit")
      ->type_name("DIR");
  run_cmd
      ->add_option("--start-from", run.start_from,
                   "start from the particle state and clock of another run's checkpoint "
                   "(a checkpoint.h5 or its run directory) instead of the scene's lattice; "
                   "the particles must be the ones this scene builds")
      ->type_name("CHECKPOINT")
      ->excludes("--restart");
  run_cmd->footer(exit_code_text);

  capsph::CalibrateArguments calibrate;
  std::string calibrate_backend;
  int calibrate_threads = 0;
  CLI::App* calibrate_cmd = app.add_subcommand(
      "calibrate", "measure the surface tension a pair-force set-up produces (Laplace drops)");
  calibrate_cmd
      ->add_option("scene", calibrate.scene,
                   "a Laplace-drop scene (cases/laplace_drop.toml) or a sessile one "
                   "(cases/sessile_drop.toml)")
      ->required();
  calibrate_cmd->add_option("--radii", calibrate.radii, "drop radii (m); default 12, 18, 24 L0")
      ->delimiter(',');
  calibrate_cmd->add_option("--set", calibrate.overrides, "override a scene key")->take_all();
  calibrate_cmd->add_option("--out", calibrate.out,
                            "calibration file (default output/calibration/<scene>.toml)");
  calibrate_cmd->add_option("--backend", calibrate_backend, backend_help());
  calibrate_cmd->add_option("--threads", calibrate_threads, "OpenMP threads")
      ->check(CLI::NonNegativeNumber);
  calibrate_cmd->add_flag("--force", calibrate.force, "recompute even if the file matches");
  calibrate_cmd->add_flag("--contact-angle", calibrate.contact_angle,
                          "calibrate the static contact angle against s_ls/s_ll from sessile drops "
                          "(docs/sessile.md) instead of sigma (a sessile scene selects it itself)");
  calibrate_cmd
      ->add_option("--ratios", calibrate.ratios,
                   "s_ls/s_ll of the sessile runs (default 0.25,0.5,0.8,0.95)")
      ->delimiter(',');
  calibrate_cmd
      ->add_option("--branch", calibrate.branch,
                   "advancing (default), receding or both (fit on advancing)")
      ->check(CLI::IsMember({"advancing", "receding", "both"}));

  capsph::StudyArguments study;
  CLI::App* study_cmd = app.add_subcommand(
      "study",
      "dynamic contact angle vs capillary number: many runs of a tube scene, fitted "
      "(docs/study.md)");
  study_cmd->add_option("study_file", study.study_file, "study file (TOML, see docs/study.md)")
      ->required();
  study_cmd->add_option("--out", study.out, "output directory (default output/study/<name>)");
  study_cmd
      ->add_option("--jobs", study.jobs,
                   "runs at once (default: the study file's jobs, else cores / threads)")
      ->check(CLI::PositiveNumber);
  study_cmd
      ->add_option("--threads", study.threads, "threads per run (default: the study file's, 1)")
      ->check(CLI::PositiveNumber);
  study_cmd->add_option("--backend", study.backend,
                        "backend of every run: " + capsph::available_backends_text());
  study_cmd->add_flag("--force", study.force, "rerun even the runs whose output matches");
  study_cmd->add_flag("--no-figures", study.no_figures, "do not run scripts/figures_study.py");
  study_cmd->add_flag("--check", study.check,
                      "read the study file and every run's scene, print the runs, run nothing");
  study_cmd->footer(
      "Exit codes: 0 every run completed; 1 a run failed (listed with its log); 2 bad input "
      "(study file, scene, overrides: nothing is written); 130/143 stopped by SIGINT/SIGTERM");

  capsph::ChooseArguments choose;
  CLI::App* choose_cmd = app.add_subcommand(
      "choose", "the cheapest measured setting whose error meets a bound (docs/tradeoff.md)");
  choose_cmd->add_option("quantity", choose.quantity,
                         "laplace_sigma, sessile_theta, tube_theta_d or dam_break_front "
                         "(--list: what the table measures)");
  choose_cmd->add_option("--error", choose.error,
                         "the error bound against the reference: relative (1% or 0.01) or, for "
                         "an angle, degrees (0.5deg)");
  choose_cmd->add_option("--table", choose.table,
                         "the measured table (default: data/tradeoff_table.toml next to the "
                         "program)");
  choose_cmd->add_flag("--list", choose.list, "list the measured quantities and stop");
  choose_cmd->footer(
      "Exit codes: 0 a measured setting meets the bound; 1 none does (the most accurate one is "
      "named); 2 bad input (unknown quantity, malformed bound or table). A table older than the "
      "physics it describes is reported as a warning on stderr.");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? success : bad_input;
  }
  const std::string command_line = capsph::command_line_string(argc, argv);
  try {
    if (*run_cmd) return run_command(run, command_line);
    if (*calibrate_cmd) {
      calibrate.backend = calibrate_backend.empty() ? capsph::available_backends().front()
                                                    : capsph::parse_backend(calibrate_backend);
      KokkosSession kokkos(calibrate_threads);
      return capsph::calibrate_command(calibrate, std::cout);
    }
    if (*choose_cmd) {
      if (!choose.list && (choose.quantity.empty() || choose.error.empty()))
        throw std::invalid_argument("choose: give QUANTITY and --error E, or --list");
      return capsph::choose_command(choose, std::cout, std::cerr);
    }
    if (*study_cmd) {
      // No Kokkos here: the runs are child processes, the analysis is plain host code.
      if (!study.backend.empty()) capsph::parse_backend(study.backend);  // checked before running
      return capsph::study_command(study, command_line, std::cout);
    }
  } catch (const capsph::CheckpointError& e) {
    std::cerr << "capsph: error: " << e.what() << "\n";
    return bad_input;
  } catch (const capsph::SceneError& e) {
    std::cerr << "capsph: error: " << e.what() << "\n";
    return bad_input;
  } catch (const std::invalid_argument& e) {
    std::cerr << "capsph: error: " << e.what() << "\n";
    return bad_input;
  } catch (const std::exception& e) {
    std::cerr << "capsph: error: " << e.what() << "\n";
    return runtime_failure;
  }
  return success;
}
