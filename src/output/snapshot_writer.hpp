#pragma once
// Particle snapshots: one HDF5 file per snapshot with every field of the particle state, plus an
// XDMF index (particles.xmf) over all snapshots so far for ParaView. Layout in
// docs/output_format.md.
#include "output/run_info.hpp"
#include "output/snapshot_layout.hpp"
#include "output/xdmf.hpp"
#include "state/particle_state.hpp"

#include <Kokkos_Core.hpp>

#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

namespace capsph {

// Layout version of the snapshot files (root attribute format_version).
inline constexpr int snapshot_format_version = 2;

// Writes one snapshot file atomically: the datasets of particle_snapshot_layout() (the
// positions as /coordinates (N, 3), vectors as /fields/<name> (N, 3) with z = 0, density and
// pressure split into fluid and solid arrays, every other field as it is; real values float64,
// int values int32), /vertices (0..N-1, the XDMF vertex cells), the legend's names in /legend,
// root attributes time, step and particle_count, and the run metadata in /run. Returns the
// datasets it wrote, for the XDMF index (file: the file's name). Throws std::runtime_error
// naming `path` on failure (nothing is then left under `path`), or if the fields do not all have
// the same length.
XdmfSnapshot write_snapshot_file(const std::filesystem::path& path,
                                 const ParticleState<Kokkos::HostSpace>& state, double time,
                                 long step, const RunInfo& info, const SnapshotLegend& legend);

// The XDMF index entry of a snapshot file written by write_snapshot_file, from its time, step
// and particle count alone (the datasets follow from the field list).
XdmfSnapshot snapshot_record(const std::string& file, double time, long step,
                             std::size_t particles);

class SnapshotWriter {
 public:
  // Creates output_dir/snapshots if missing (throws std::runtime_error naming it if it cannot).
  SnapshotWriter(std::filesystem::path output_dir, RunInfo info, SnapshotLegend legend = {});

  // Writes output_dir/snapshots/snap_NNNNNN.h5 (NNNNNN = number of snapshots written before,
  // zero-padded to six digits) and rewrites output_dir/particles.xmf to list it; returns the
  // snapshot's path. Throws std::runtime_error naming the file on failure.
  std::filesystem::path write(const ParticleState<Kokkos::HostSpace>& state, double time,
                              long step);
  // A state in another memory space is copied to the host first.
  template <class MemorySpace,
            class = std::enable_if_t<!std::is_same_v<MemorySpace, Kokkos::HostSpace>>>
  std::filesystem::path write(const ParticleState<MemorySpace>& state, double time, long step) {
    return write(create_host_copy(state), time, step);
  }

  // Lists a snapshot this run wrote before (a restarted run continues the numbering and the
  // index after it); write_index() then rewrites particles.xmf.
  void add_written(double time, long step, std::size_t particles);
  void write_index() const;

  std::size_t count() const { return snapshots_.size(); }
  const std::filesystem::path& output_dir() const { return output_dir_; }
  std::filesystem::path xdmf_path() const { return output_dir_ / "particles.xmf"; }
  const std::vector<XdmfSnapshot>& snapshots() const { return snapshots_; }

 private:
  std::string next_file() const;  // snapshots/snap_NNNNNN.h5, relative to output_dir

  std::filesystem::path output_dir_;
  RunInfo info_;
  SnapshotLegend legend_;
  std::vector<XdmfSnapshot> snapshots_;
};

}  // namespace capsph
