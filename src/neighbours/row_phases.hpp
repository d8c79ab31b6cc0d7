#pragma once
// Symmetric pair sums without atomics: rows of cells swept in phases.
//
// A row sweep takes each particle of one cell row in list order, visits the neighbours that come
// after it (for_each_forward_range: its own row past it, and the rows above), computes each pair
// term once and adds it to both particles: to the particle's own lane accumulators and, in
// memory, to the neighbour's. A sweep of row r therefore writes rows r .. r + rows_ahead.
// Rows whose write windows are disjoint run in parallel; a phase holds every
// (rows_ahead + 1)-th row, and the phases run one after the other. Every particle then receives
// its terms in an order fixed by the cell list alone (phase by phase, each sweep in list order),
// so the sums are bitwise the same on every thread count and backend.
//
// In a periodic y direction the window of the top rows wraps to the bottom ones. The rows
// [0, m), m the largest multiple of rows_ahead + 1 not above ny, are phased as above; each of the
// remaining rows is a phase of its own.
//
// Each phase is a handful of long work items: the right shape for CPU threads, the wrong one for
// a GPU (kernels/forces/force_stage.hpp keeps the gather loops there).
#include "neighbours/cell_grid.hpp"

#include <Kokkos_Core.hpp>

#include <cmath>

namespace capsph {

// Rows above its own that a particle's search of `cutoff` can reach.
inline int rows_ahead(const CellGrid& g, const Real cutoff) {
  return static_cast<int>(std::ceil(cutoff * (1 + CellGrid::search_margin) * g.inv_cell_y));
}

// Calls sweep.row(r) for every cell row r of the grid, in phases of rows that write disjoint
// rows (see the header), on ExecSpace. Rows are uneven (walls, free surfaces), so the rows of a
// phase are handed out dynamically; that changes who sweeps a row, not what a row receives.
template <class ExecSpace, class Sweep>
void sweep_rows_in_phases(const char* label, const CellGrid& g, const Real cutoff,
                          const Sweep& sweep) {
  const int stride = rows_ahead(g, cutoff) + 1;
  const int phased = g.periodic_y ? g.ny - g.ny % stride : g.ny;
  using Policy = Kokkos::RangePolicy<ExecSpace, Kokkos::Schedule<Kokkos::Dynamic>>;
  for (int phase = 0; phase < stride && phase < phased; ++phase) {
    const int rows = (phased - phase + stride - 1) / stride;
    Kokkos::parallel_for(
        label, Policy(0, rows, Kokkos::ChunkSize(1)),
        KOKKOS_LAMBDA(const int k) { sweep.row(phase + k * stride); });
  }
  for (int r = phased; r < g.ny; ++r)
    Kokkos::parallel_for(
        label, Policy(0, 1), KOKKOS_LAMBDA(const int) { sweep.row(r); });
}

}  // namespace capsph
