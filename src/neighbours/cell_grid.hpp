#pragma once
// The uniform grid of cells behind the neighbour search, as a plain struct kernels can copy.
//
// Cells are a chosen size up to the largest cut-off any kernel uses; the pair loop walks as many
// cells as a cut-off spans (src/neighbours/pair_loop.hpp). In a periodic direction the cells
// tile the period exactly, and the period must be longer than the span of the largest cut-off
// (2 cut-offs plus a cell), so no cell is visited twice.
//
// Particles outside the domain: in a periodic direction positions are wrapped into the period;
// in a bounded direction a particle beyond the domain is *flagged* (CellList::build reports it,
// and the solver stops with a diagnosis) and binned into the nearest edge cell, so no index is
// ever out of range.
#include "core/box.hpp"
#include "core/kokkos_compat.hpp"
#include "core/types.hpp"

#include <string>

namespace capsph {

struct CellGrid {
  Real x0 = 0, y0 = 0;              // lower corner of the domain
  Real length_x = 0, length_y = 0;  // domain size (the period in a periodic direction)
  Real inv_cell_x = 0, inv_cell_y = 0;
  Real cell_x_size = 0, cell_y_size = 0;
  int nx = 1, ny = 1;
  bool periodic_x = false, periodic_y = false;

  Real cutoff = 0;  // the largest cut-off the grid was made for

  // Relative widening of a searched span: binning rounds (x - x0) / size, which can move a
  // particle an ulp or so across a cell edge.
  static constexpr Real search_margin = 1e-9;

  KOKKOS_INLINE_FUNCTION int num_cells() const { return nx * ny; }

  // Clamps in floating point before converting: converting a value outside int's range (far
  // outside the grid, +-inf, NaN) is undefined behaviour. For t >= 0 truncation is floor.
  KOKKOS_INLINE_FUNCTION static int clamped_index(Real t, int n) {
    if (!(t >= 0)) return 0;  // negative or NaN
    if (t >= n) return n - 1;
    return static_cast<int>(t);
  }
  KOKKOS_INLINE_FUNCTION int cell_column(Real x) const {
    return clamped_index((x - x0) * inv_cell_x, nx);
  }
  KOKKOS_INLINE_FUNCTION int cell_row(Real y) const {
    return clamped_index((y - y0) * inv_cell_y, ny);
  }
  KOKKOS_INLINE_FUNCTION int cell_of(Real x, Real y) const {
    return cell_row(y) * nx + cell_column(x);
  }
  KOKKOS_INLINE_FUNCTION bool inside(Real x, Real y) const {
    return x >= x0 && x <= x0 + length_x && y >= y0 && y <= y0 + length_y;
  }
  // Maps a coordinate into [x0, x0 + length) in a periodic direction.
  KOKKOS_INLINE_FUNCTION static Real wrap(Real x, Real origin, Real length) {
    Real w = x - length * math::floor((x - origin) / length);
    if (w >= origin + length) w -= length;  // rounding of x just below origin
    if (w < origin) w = origin;
    return w;
  }

  // Largest cut-off the stencil search is exact for.
  Real max_cutoff() const { return cutoff; }
};

// Cells per SPH support in the solver's grid: 2 was fastest on the dam break (1 thread, CPU
// seconds for 0.01 s: 1 cell 2.74 s, 2 cells 2.61 s, 3 cells 2.87 s; docs/performance.md).
constexpr int cells_per_support = 2;
constexpr int columns_per_support = 4;

// Builds the grid for a domain box and the largest cut-off in use, with cells of at least
// cell_size (<= max_cutoff; default: the cut-off). Throws std::invalid_argument with the reason
// when the domain cannot hold a valid grid (empty box, too small a period).
CellGrid make_cell_grid(const Box& domain, Real max_cutoff, bool periodic_x, bool periodic_y);
CellGrid make_cell_grid(const Box& domain, Real max_cutoff, bool periodic_x, bool periodic_y,
                        Real cell_size);
// The same with cells cell_width wide (x) and cell_height high (y).
CellGrid make_cell_grid(const Box& domain, Real max_cutoff, bool periodic_x, bool periodic_y,
                        Real cell_width, Real cell_height);

}  // namespace capsph
