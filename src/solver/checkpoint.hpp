#pragma once
// Checkpoints: everything a run needs to continue exactly where it stopped, in one HDF5 file
// (output_dir/checkpoint.h5) replaced atomically, so the file on disk is always the last
// complete checkpoint. A run continued from it (`capsph run SCENE --restart DIR`) reproduces
// the uninterrupted run bit for bit: the particle state is stored in its current order with the
// accelerations of its last force evaluation, the solver's clock and time step exactly, and the
// driver's output cadence, so the restarted run writes the same snapshots and rows.
// Layout in docs/reliability.md.
#include "output/run_info.hpp"
#include "scene/scene.hpp"
#include "solver/simulation.hpp"
#include "state/particle_state.hpp"

#include <Kokkos_Core.hpp>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace capsph {

// A checkpoint that cannot be used: missing, unreadable, of another format, or written for
// another scene. The message names the file and what is wrong.
struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// output_dir/checkpoint.h5
std::filesystem::path checkpoint_path(const std::filesystem::path& output_dir);

// The scene a checkpoint was written for.
struct CheckpointScene {
  std::string file;                    // as given on the command line
  std::string text;                    // the scene file's text
  std::vector<std::string> overrides;  // --set key=value, in order
  std::string
      parameters;        // describe_scene(): the resolved parameters, provenance comments included
  std::string resolved;  // the same without provenance (file, overrides): what a restart compares
};
CheckpointScene checkpoint_scene(const Scene& scene);

// Throws CheckpointError, naming `path` and the first differing parameter, unless `scene`
// resolves to the same parameters as the checkpoint's scene. A comment, the file's name or the
// route to a value (file or --set) may differ; any parameter may not.
void require_same_scene(const CheckpointScene& stored, const Scene& scene,
                        const std::filesystem::path& path);

// A snapshot written before the checkpoint: snapshots/snap_NNNNNN.h5 with NNNNNN its position.
struct SnapshotMark {
  double time = 0;
  long step = 0;
  long particles = 0;
};

// What the run driver has written so far and when it writes next.
struct OutputProgress {
  double next_snapshot = 0, next_row = 0, next_checkpoint = 0;  // cadence (simulated s)
  long last_snapshot_step = -1, last_row_step = -1;
  std::vector<SnapshotMark> snapshots;
  std::vector<std::string> series_columns;
  std::vector<double> series_rows;  // every row so far, row-major, series_columns.size() each
  double wall_time = 0;             // s spent in the sessions before
};

struct Checkpoint {
  ParticleState<Kokkos::HostSpace> state;  // in the simulation's current order
  RestartPoint solver;
  CheckpointScene scene;
  OutputProgress output;
};

// Writes the checkpoint atomically (temporary file, fsync, rename: atomic_file.hpp), with the
// run metadata in /run as in a snapshot. Throws std::runtime_error naming `path` on failure;
// an older checkpoint under `path` is then left as it was.
void write_checkpoint(const std::filesystem::path& path, const Checkpoint& checkpoint,
                      const RunInfo& info);

// Reads a checkpoint back, every value bit for bit. Throws CheckpointError naming `path`.
Checkpoint read_checkpoint(const std::filesystem::path& path);

}  // namespace capsph
