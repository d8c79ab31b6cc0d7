#include "neighbours/cell_grid.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace capsph {

namespace {
// The pair loop widens its search by a relative 1e-9 (CellGrid::search_margin) to absorb the
// rounding of binning by floor((x - x0) / size). Cells are made a relative 2e-9 wider than asked,
// so that a cut-off equal to the cell size still spans at most 3 cells per direction.
constexpr double cell_margin = 2e-9;

// Number of cells and their size along one direction.
void divide(Real length, Real cell, Real cutoff, bool periodic, const char* axis, int& n,
            Real& size) {
  const double min_size = cell * (1 + cell_margin);
  if (periodic) {
    // Cells tile the period exactly: the widest whole number of cells no narrower than asked.
    // The searched span of a point, 2 cut-offs, must cover fewer cells than the period holds,
    // so that no cell is visited twice.
    const double count = std::floor(length / min_size);
    const double needed = std::floor(2 * cutoff * (1 + CellGrid::search_margin) / min_size) + 2;
    if (count < needed) {
      std::ostringstream msg;
      msg << "periodic " << axis << " length " << length << " m is too short for the largest "
          << "cut-off " << cutoff << " m; make the period at least 3 cut-offs long";
      throw std::invalid_argument(msg.str());
    }
    n = static_cast<int>(count);
    size = length / n;
  } else {
    n = static_cast<int>(std::ceil(length / min_size));
    if (n < 1) n = 1;
    size = min_size;
  }
}
}  // namespace

CellGrid make_cell_grid(const Box& domain, Real max_cutoff, bool periodic_x, bool periodic_y) {
  return make_cell_grid(domain, max_cutoff, periodic_x, periodic_y, max_cutoff);
}

CellGrid make_cell_grid(const Box& domain, Real max_cutoff, bool periodic_x, bool periodic_y,
                        Real cell_size) {
  return make_cell_grid(domain, max_cutoff, periodic_x, periodic_y, cell_size, cell_size);
}

CellGrid make_cell_grid(const Box& domain, Real max_cutoff, bool periodic_x, bool periodic_y,
                        Real cell_width, Real cell_height) {
  if (!(max_cutoff > 0) || !std::isfinite(max_cutoff))
    throw std::invalid_argument("neighbour search cut-off must be positive and finite");
  for (const Real size : {cell_width, cell_height})
    if (!(size > 0) || !(size <= max_cutoff))
      throw std::invalid_argument("neighbour cell size must be positive and at most the cut-off");
  const Real lx = domain.xmax - domain.xmin, ly = domain.ymax - domain.ymin;
  if (!(lx > 0) || !(ly > 0) || !std::isfinite(lx) || !std::isfinite(ly))
    throw std::invalid_argument("domain box is empty or not finite");
  const double cells = std::ceil(lx / cell_width) * std::ceil(ly / cell_height);
  if (cells > 2.0e8)
    throw std::invalid_argument("domain holds too many neighbour cells (" + std::to_string(cells) +
                                "); is the domain or the cut-off in the wrong unit?");
  CellGrid g;
  g.x0 = domain.xmin;
  g.y0 = domain.ymin;
  g.length_x = lx;
  g.length_y = ly;
  g.periodic_x = periodic_x;
  g.periodic_y = periodic_y;
  divide(lx, cell_width, max_cutoff, periodic_x, "x", g.nx, g.cell_x_size);
  divide(ly, cell_height, max_cutoff, periodic_y, "y", g.ny, g.cell_y_size);
  g.cutoff = max_cutoff;
  g.inv_cell_x = 1 / g.cell_x_size;
  g.inv_cell_y = 1 / g.cell_y_size;
  return g;
}

}  // namespace capsph
