#pragma once
// The pair-loop primitives every physics kernel uses.
//
// Cells are numbered row by row and the cell list stores their particles in that order, so the
// cells of one row that can hold neighbours of a point are one contiguous run of the list.
// for_each_candidate_range() walks the rows within the cut-off and hands each run to the kernel
// as [begin, end), trimmed to the columns the cut-off circle reaches in that row. A kernel then
// walks the run with for_each_lane(): blocks of simd_lanes candidates, one per vector lane, each
// lane summing into its own accumulator. The compiler vectorises the fixed-length block loop
// (runs are ~20 candidates, too short for its own vectorised loops to start), and the summation
// order is fixed by the code: lane l of every block, then the lanes in order.
// Cells may be smaller than the cut-off (the solver's are half the SPH support high and a
// quarter wide), which cuts the candidates per particle from 9 c^2 (3x3 cells of the cut-off c)
// to about 4.5 c^2. for_each_forward_range() is the half of the search the symmetric sweeps use
// (row_phases.hpp), for_each_lane_giving() their block loop.
//
// Runs are positions in the list's cell order. Kernels that read particle k as list position k
// need the state in cell order (CellList::reorder after build); the solver reorders at every
// build. for_each_neighbour() goes through the list's index array and works on any order.
//
// The visiting order (rows bottom to top, columns left to right, list order inside) depends only
// on the cell list, so sums over it are the same on every thread count.
#include "core/one_if.hpp"
#include "neighbours/cell_list.hpp"

#include <type_traits>

// Vectorise the next loop, with these reductions (e.g. CAPSPH_SIMD(reduction(+ : sum))).
// The lane order of a vectorised sum is fixed by the compiled code, not by the thread count.
#define CAPSPH_PRAGMA(text) _Pragma(#text)
#if defined(__CUDA_ARCH__) || defined(__HIP_DEVICE_COMPILE__)
#define CAPSPH_SIMD(...)
#else
#define CAPSPH_SIMD(...) CAPSPH_PRAGMA(omp simd __VA_ARGS__)
#endif

namespace capsph {

// Candidates per block of for_each_lane: 8 doubles fill an AVX-512 register, two AVX2 ones.
constexpr int simd_lanes = 8;

// The sweeps' candidate and lane index: 64 bits, like the doubles, because GCC sizes a
// vectorised loop by its narrowest element type. With an int index (or any 32-bit load, see
// forces/partner_data.hpp) a block would need 16-int vectors, longer than the block, and GCC 12
// then runs the block's doubles as two 256-bit halves instead of one AVX-512 vector.
using PairIndex = long;

// The index of a gather loop whose pair arithmetic is S (for_each_lane, through the visitor's
// Index; int by default): as wide as S, so that with no 32-bit loads a double block is one
// AVX-512 vector, and a float block, sized by its floats anyway, does not pay for 64-bit lane
// arithmetic. A 64-bit index in a loop that still loads 32-bit data costs: the capillary loop
// ran 20 % slower with it while it read int material ids (measured on the tube).
template <class S>
using LaneIndex = std::conditional_t<sizeof(S) == 8, PairIndex, int>;

// Calls visit.term(k, lane, valid) for the list positions [begin, end) in blocks of simd_lanes:
// k = block + lane, valid = k < end. Positions past `end` are read (and must add nothing) so the
// block has a fixed length; in the last block of an n-particle array they are clamped to n - 1.
template <class LaneVisitor>
KOKKOS_FORCEINLINE_FUNCTION void for_each_lane(const int begin, const int end, const int n,
                                               LaneVisitor& visit) {
  using Index = typename LaneVisitor::Index;
  int block = begin;
  for (; block < end && block + simd_lanes <= n; block += simd_lanes) {
    CAPSPH_SIMD()
    for (Index lane = 0; lane < simd_lanes; ++lane)
      visit.term(block + lane, lane, block + lane < end);
  }
  for (; block < end; block += simd_lanes)
    for (Index lane = 0; lane < simd_lanes; ++lane)
      visit.term(block + lane < n ? block + lane : n - 1, lane, block + lane < end);
}

// for_each_lane for the symmetric sweeps (neighbours/row_phases.hpp): after the terms of a
// block, visit.give(k, lane, inside) hands lane's share of the pair to particle k when `inside`,
// i.e. for the lanes inside the run only: the lanes past it may belong to a row another thread
// sweeps. give() must touch k's sums only under `if (inside)`; the vectoriser turns that into
// masked loads and stores, which leave the other lanes' memory untouched (GCC never introduces
// stores a branch did not have: -fno-allow-store-data-races is its default). A full block
// passes inside = true. Masked, the last block of a run costs one vector loop instead of a
// lane-by-lane loop with an unpredictable trip count (the dam-break step 4 % faster).
template <class LaneVisitor>
KOKKOS_FORCEINLINE_FUNCTION void for_each_lane_giving(const int begin, const int end, const int n,
                                                      LaneVisitor& visit) {
  int block = begin;
  for (; block < end && block + simd_lanes <= n; block += simd_lanes) {
    CAPSPH_SIMD()
    for (PairIndex lane = 0; lane < simd_lanes; ++lane)
      visit.term(block + lane, lane, block + lane < end);
    if (block + simd_lanes <= end) {
      CAPSPH_SIMD()
      for (PairIndex lane = 0; lane < simd_lanes; ++lane) visit.give(block + lane, lane, true);
    } else {
      CAPSPH_SIMD()
      for (PairIndex lane = 0; lane < simd_lanes; ++lane)
        visit.give(block + lane, lane, block + lane < end);
    }
  }
  for (; block < end; block += simd_lanes)
    for (int lane = 0; lane < simd_lanes; ++lane) {
      const int k = block + lane < n ? block + lane : n - 1;
      visit.term(k, lane, block + lane < end);
      if (block + lane < end) visit.give(k, lane, true);
    }
}

// Sum of the lane accumulators, in lane order.
template <class S>
KOKKOS_FORCEINLINE_FUNCTION S sum_lanes(const S (&lanes)[simd_lanes]) {
  S sum = 0;
  for (int lane = 0; lane < simd_lanes; ++lane) sum += lanes[lane];
  return sum;
}

// Base of a kernel's run visitor: Derived provides term(k, lane, valid) and gets the run's
// periodic shift (add it to x_k, y_k) from here. n: particles in the state.
template <class Derived>
struct LaneWalk {
  using Index = int;  // for_each_lane's; a visitor may choose LaneIndex<S>
  int n;
  Real shift_x = 0, shift_y = 0;
  KOKKOS_FORCEINLINE_FUNCTION void operator()(const int begin, const int end, const Real sx,
                                              const Real sy) {
    shift_x = sx;
    shift_y = sy;
    for_each_lane(begin, end, n, static_cast<Derived&>(*this));
  }
};

// The same for a symmetric sweep's visitor, which also provides give(k, lane).
template <class Derived>
struct GivingLaneWalk : LaneWalk<Derived> {
  KOKKOS_FORCEINLINE_FUNCTION void operator()(const int begin, const int end, const Real sx,
                                              const Real sy) {
    this->shift_x = sx;
    this->shift_y = sy;
    for_each_lane_giving(begin, end, this->n, static_cast<Derived&>(*this));
  }
};

// r_ij = (xi, yi) - x_j (the periodic image next to i) and r^2, in the pair arithmetic S.
// The difference is taken in double, then rounded: in mixed precision the positions stay double
// and only the separation, small next to the coordinates, is rounded to float.
template <class S>
struct Separation {
  S rx, ry, r2;
};
template <class S, class Walk, class PositionView>
KOKKOS_FORCEINLINE_FUNCTION Separation<S> separation(const Walk& walk, const Real xi, const Real yi,
                                                     const PositionView& x, const PositionView& y,
                                                     const PairIndex j) {
  const S rx = static_cast<S>(xi - (x(j) + walk.shift_x));
  const S ry = static_cast<S>(yi - (y(j) + walk.shift_y));
  return {rx, ry, rx * rx + ry * ry};
}

namespace detail {
// Floor of a cell coordinate, clamped to [lo, hi] in floating point first (NaN gives lo) so the
// conversion never overflows.
KOKKOS_INLINE_FUNCTION int clamped_floor(Real t, int lo, int hi) {
  if (!(t >= lo)) return lo;
  if (t >= hi) return hi;
  return static_cast<int>(math::floor(t));
}

// The unwrapped rows [r0, r1] a search of `reach` around yi covers; in a periodic direction
// they may leave [0, ny) by less than one period.
struct RowSpan {
  int r0, r1;
};
KOKKOS_INLINE_FUNCTION RowSpan rows_within(const CellGrid& g, const Real yi, const Real reach) {
  const int row_lo = g.periodic_y ? -g.ny : 0, row_hi = g.periodic_y ? 2 * g.ny - 1 : g.ny - 1;
  return {clamped_floor((yi - reach - g.y0) * g.inv_cell_y, row_lo, row_hi),
          clamped_floor((yi + reach - g.y0) * g.inv_cell_y, row_lo, row_hi)};
}

// Visits the list positions >= first of cells [cell_lo, cell_end), if any.
template <class MemorySpace, class RangeVisitor>
KOKKOS_FORCEINLINE_FUNCTION void visit_cells(const CellListView<MemorySpace>& cells,
                                             const int cell_lo, const int cell_end, const int first,
                                             const Real shift_x, const Real shift_y,
                                             RangeVisitor& visit) {
  const int begin = cells.cell_begin(cell_lo), end = cells.cell_begin(cell_end);
  const int from = begin > first ? begin : first;
  if (from < end) visit(from, end, shift_x, shift_y);
}

// Visits the runs of unwrapped row r that the circle of `reach` around (xi, yi) can touch,
// keeping only list positions >= first (first = 0: the whole run).
template <class MemorySpace, class RangeVisitor>
KOKKOS_INLINE_FUNCTION void visit_row(const CellListView<MemorySpace>& cells, const int r,
                                      const Real xi, const Real yi, const Real reach,
                                      const int first, RangeVisitor& visit) {
  const CellGrid& g = cells.grid;
  const int col_lo = g.periodic_x ? -g.nx : 0, col_hi = g.periodic_x ? 2 * g.nx - 1 : g.nx - 1;
  // Nearest distance from yi to the row's span, and the half-width of the circle there.
  const Real row_bottom = g.y0 + r * g.cell_y_size, row_top = row_bottom + g.cell_y_size;
  const Real dy = yi < row_bottom ? row_bottom - yi : (yi > row_top ? yi - row_top : Real(0));
  const Real half2 = reach * reach - dy * dy;
  if (half2 < 0) return;
  const Real half = math::sqrt(half2);
  int row = r;
  Real shift_y = 0;
  if (row < 0) {
    row += g.ny;
    shift_y = -g.length_y;
  } else if (row >= g.ny) {
    row -= g.ny;
    shift_y = g.length_y;
  }
  const int c0 = clamped_floor((xi - half - g.x0) * g.inv_cell_x, col_lo, col_hi);
  const int c1 = clamped_floor((xi + half - g.x0) * g.inv_cell_x, col_lo, col_hi);
  const int start = row * g.nx;
  // Split the column range where it wraps: at most one wrap, since it is shorter than nx.
  if (c0 < 0) {
    visit_cells(cells, start + c0 + g.nx, start + g.nx, first, -g.length_x, shift_y, visit);
    visit_cells(cells, start, start + c1 + 1, first, Real(0), shift_y, visit);
  } else if (c1 >= g.nx) {
    visit_cells(cells, start + c0, start + g.nx, first, Real(0), shift_y, visit);
    visit_cells(cells, start, start + c1 - g.nx + 1, first, g.length_x, shift_y, visit);
  } else {
    visit_cells(cells, start + c0, start + c1 + 1, first, Real(0), shift_y, visit);
  }
}
}  // namespace detail

// Calls visit(begin, end, shift_x, shift_y) for every run of list positions whose cells can hold
// particles within `cutoff` of (xi, yi), the list's skin included (CellListView::skin: particles
// have moved less than it since they were binned). The shifts are to be added to x_j and y_j to
// get the periodic image next to (xi, yi). Runs may hold particles beyond the cut-off: the kernel
// tests r^2 itself.
template <class MemorySpace, class RangeVisitor>
KOKKOS_INLINE_FUNCTION void for_each_candidate_range(const CellListView<MemorySpace>& cells,
                                                     const Real xi, const Real yi,
                                                     const Real cutoff, RangeVisitor& visit) {
  const Real reach = (cutoff + cells.skin) * (1 + CellGrid::search_margin);
  const detail::RowSpan rows = detail::rows_within(cells.grid, yi, reach);
  for (int r = rows.r0; r <= rows.r1; ++r) detail::visit_row(cells, r, xi, yi, reach, 0, visit);
}

// The half of for_each_candidate_range that comes after list position i, the particle at
// (xi, yi): its own row past position i and the rows above. Of every pair within the cut-off
// exactly one particle visits the other this way (the full search is symmetric: each particle
// of a pair within the cut-off finds the other), so pair terms can be computed once and given
// to both particles (neighbours/row_phases.hpp says how, without atomics).
//
// With a skin, particle i's own row is the one it was binned into (from its position then, yb),
// and the rows above are searched from its position now with the skin added: of every pair within
// the cut-off the one earlier in the list still visits the other, and only it.
template <class MemorySpace, class RangeVisitor>
KOKKOS_INLINE_FUNCTION void for_each_forward_range(const CellListView<MemorySpace>& cells,
                                                   const int i, const Real xi, const Real yi,
                                                   const Real cutoff, RangeVisitor& visit) {
  const Real reach = (cutoff + cells.skin) * (1 + CellGrid::search_margin);
  const detail::RowSpan rows = detail::rows_within(cells.grid, yi, reach);
  const int own_row = cells.row_of(i);  // the row the list binned i into
  detail::visit_row(cells, own_row, xi, yi, reach, i + 1, visit);
  for (int r = own_row + 1; r <= rows.r1; ++r) detail::visit_row(cells, r, xi, yi, reach, 0, visit);
}

namespace detail {
template <class MemorySpace, class PositionView, class Visitor>
struct PairsOfRuns {
  const CellListView<MemorySpace>& cells;
  const PositionView &x, &y;
  Real xi, yi, cutoff2;
  Visitor& visit;
  KOKKOS_INLINE_FUNCTION void operator()(const int begin, const int end, const Real shift_x,
                                         const Real shift_y) const {
    for (int k = begin; k < end; ++k) {
      const int j = cells.cell_particles(k);
      const Real rx = xi - (x(j) + shift_x);
      const Real ry = yi - (y(j) + shift_y);
      const Real r2 = rx * rx + ry * ry;
      if (r2 < cutoff2) visit(j, rx, ry, r2);
    }
  }
};
}  // namespace detail

// Calls visit(j, rx, ry, r2) for every particle j with r2 = |r|^2 < cutoff2, r = (xi, yi) - x_j
// (the periodic image of j next to the point). The particle at the point itself is visited too
// (r2 = 0): density sums want it, force kernels skip j == i. Works on any particle order.
template <class MemorySpace, class PositionView, class Visitor>
KOKKOS_INLINE_FUNCTION void for_each_neighbour(const CellListView<MemorySpace>& cells,
                                               const PositionView& x, const PositionView& y,
                                               const Real xi, const Real yi, const Real cutoff2,
                                               Visitor& visit) {
  const detail::PairsOfRuns<MemorySpace, PositionView, Visitor> runs{cells, x,       y,    xi,
                                                                     yi,    cutoff2, visit};
  for_each_candidate_range(cells, xi, yi, math::sqrt(cutoff2), runs);
}

}  // namespace capsph
