#pragma once
// Runs a scene to its end time on a chosen backend, writing snapshots, the time series, the run
// record (src/output) and checkpoints (solver/checkpoint.hpp), with a progress line and a final
// summary. `capsph run` is this. A run stops early, with a checkpoint, when asked to
// (RunOptions::stop_signal), and continues from its checkpoint bit for bit (RunOptions::restart).
#include "core/backend.hpp"
#include "output/run_record.hpp"
#include "scene/scene.hpp"

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>

namespace capsph {

struct RunOptions {
  std::string output_dir = "output";
  Backend backend = Backend::openmp;
  std::string command_line;
  bool progress = true;          // progress line on the log stream
  bool log_is_terminal = false;  // redraw one line instead of appending lines
  // Simulated seconds between checkpoints (0: none on the way; one is always written at the end
  // and when the run is stopped).
  double checkpoint_interval = 0;
  // Continue the run in output_dir from its checkpoint instead of starting it; the scene must be
  // the one the checkpoint was written for (CheckpointError otherwise).
  bool restart = false;
  // Start from another run's checkpoint (file or run directory) instead of the scene's lattice:
  // its particle state and clock, this scene's physics (solver/start_from.hpp). Not with restart.
  std::string start_from;
  // Polled once per step: a non-zero value (a signal number) stops the run at the end of the
  // current step, after writing a checkpoint. Empty: never stops early.
  std::function<int()> stop_signal;
};

enum class RunEnd {
  completed,    // reached the end time (or time.max_steps)
  diverged,     // DivergenceError: the snapshots so far are kept
  interrupted,  // stopped by stop_signal, checkpoint written
};

struct RunResult {
  RunSummary summary;
  RunEnd end = RunEnd::completed;
  int signal = 0;                       // the stop signal when interrupted
  std::filesystem::path checkpoint;     // the last checkpoint written (empty: none)
  std::filesystem::path last_snapshot;  // the last snapshot written (empty: none)
};

// Runs the scene. Neither divergence nor a stop request is an exception: the result says how the
// run ended and the summary's status says "failed: <diagnosis> ..." or "interrupted ...".
// Set-up and output failures throw (std::runtime_error; CheckpointError for a bad restart).
RunResult run_scene(const Scene& scene, const RunOptions& options, std::ostream& log);

// The summary as printed at the end of a run.
void print_summary(const RunSummary& summary, const std::string& output_dir, std::ostream& out);

}  // namespace capsph
