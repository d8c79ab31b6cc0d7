#pragma once
// Sorted-hash neighbour search: a cell key per particle, a counting sort into cells (count,
// exclusive scan, fill) and cell begin/end offsets.
//
// The fill uses atomics, so the order inside a cell would depend on thread timing; each cell's
// indices are then sorted (cells hold ~10-30 particles), which makes the list, and every sum
// over it, bitwise identical on any backend and thread count.
//
// reorder() permutes every particle field into cell order so that neighbours are adjacent in
// memory; the solver calls it every few steps and the list stays valid in between (it holds
// indices, which become the identity right after a reorder).
//
// build_by_kind() sorts by kind first: all fluid particles in cell order, then all solid ones in
// cell order, each a segment with its own cell offsets (view(segment)). Pair loops then walk the
// fluid-fluid pairs, the fluid-solid ones and the solid-fluid ones as separate traversals and
// never the solid-solid pairs, which no term needs (solids feel no force).
#include "neighbours/cell_grid.hpp"
#include "state/particle_state.hpp"
#include "state/permute.hpp"

#include <Kokkos_Core.hpp>

namespace capsph {

// What a build found: particles beyond a bounded side of the domain (binned into edge cells).
struct CellListReport {
  int outside_count = 0;
  int first_outside = -1;  // index (in the state's current order) of one such particle
};

// The read-only part kernels need, copyable by value into a kernel: one segment of the list.
template <class MemorySpace>
struct CellListView {
  CellGrid grid;
  Kokkos::View<const int*, MemorySpace> cell_begin;      // ncells + 1 offsets
  Kokkos::View<const int*, MemorySpace> cell_particles;  // particle indices in cell order
  Kokkos::View<const Real*, MemorySpace> binned_y;       // y each particle was binned at
  // Searches widen by this much (m): half the list's skin, more than any particle has moved
  // since it was binned (the solver rebuilds before that), so a partner within a cut-off now
  // lies in a cell within the cut-off plus this of the searching particle.
  Real skin = 0;

  // The grid row particle i (a list position in cell order) was binned into.
  KOKKOS_INLINE_FUNCTION int row_of(const int i) const { return grid.cell_row(binned_y(i)); }
};

// The segments of a list built by kind.
enum class Segment : int { fluid = 0, solid = 1 };

template <class ExecSpace>
class CellList {
 public:
  using memory_space = typename ExecSpace::memory_space;
  using IntView = Kokkos::View<int*, memory_space>;

  // Bins the particles. Wraps positions in periodic directions into the domain (modifies x, y).
  // Allocates only when the number of cells grows or the particle count changes.
  CellListReport build(const CellGrid& grid, ParticleState<memory_space>& state);
  // The same in two segments, fluid particles first (see the header).
  CellListReport build_by_kind(const CellGrid& grid, ParticleState<memory_space>& state);
  // build_by_kind from the positions the state (in the order of that build) was binned at, as
  // binned_positions() gave them: the list of the uninterrupted run, for a restart.
  void rebin_by_kind(const CellGrid& grid, ParticleState<memory_space>& state,
                     const Kokkos::View<const Real*, memory_space>& binned_x,
                     const Kokkos::View<const Real*, memory_space>& binned_y);

  // The skin of the views (m): they search cut-off + skin / 2.
  void set_skin(Real skin) { skin_ = skin; }
  // The largest distance a particle has moved since it was binned (m).
  Real max_displacement(const ParticleState<memory_space>& state) const;
  Kokkos::View<const Real*, memory_space> binned_x() const { return binned_x_; }
  Kokkos::View<const Real*, memory_space> binned_y() const { return binned_y_; }

  // Permutes all fields of the state into the cell order of the last build; the list stays
  // valid (its indices become the identity).
  void reorder(ParticleState<memory_space>& state);

  // The whole list (built by build()), or one segment of a list built by kind.
  CellListView<memory_space> view() const;
  CellListView<memory_space> view(Segment segment) const;
  const CellGrid& grid() const { return grid_; }
  IntView cell_begin() const { return cell_begin_; }
  IntView cell_particles() const { return cell_particles_; }

  // Bytes the neighbour structures hold per particle (cell arrays and the reorder scratch
  // shared out over particles).
  double bytes_per_particle(std::size_t n) const;

 private:
  void ensure_capacity(int num_cells, int num_particles);
  CellListReport build_segments(const CellGrid& grid, ParticleState<memory_space>& state,
                                int segments, const Kokkos::View<const Real*, memory_space>& bx,
                                const Kokkos::View<const Real*, memory_space>& by);

  CellGrid grid_;
  int segments_ = 1;
  Real skin_ = 0;
  Kokkos::View<Real*, memory_space> binned_x_, binned_y_;  // positions at binning, list order
  IntView keys_;                                           // cell of each particle
  IntView cell_count_;      // particles per cell; reused as the fill cursor
  IntView cell_begin_;      // exclusive scan of the counts, segments x ncells + 1 entries
  IntView cell_particles_;  // particle indices grouped by cell, ascending inside each cell
  StatePermuter<ExecSpace> permuter_;
};

}  // namespace capsph

#include "neighbours/cell_list_impl.hpp"
