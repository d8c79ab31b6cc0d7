#pragma once
// Implementation of CellList (included by cell_list.hpp).
#include "core/kokkos_compat.hpp"

#include <cmath>

namespace capsph {

namespace detail {

template <class MemorySpace>
struct AssignCellKeys {
  using RealView = Kokkos::View<Real*, MemorySpace>;
  CellGrid grid;
  RealView x, y;
  Kokkos::View<int*, MemorySpace> keys, count;
  Kokkos::View<const int*, MemorySpace> kind;  // with two segments: solids after the fluids
  int segments;
  Kokkos::View<const Real*, MemorySpace> bx, by;  // given binning positions (restart), or empty

  // Reduces the number of particles beyond a bounded side of the domain.
  KOKKOS_INLINE_FUNCTION void operator()(const int i, int& outside) const {
    Real xi, yi;
    if (bx.extent(0) > 0) {
      xi = bx(i);
      yi = by(i);
    } else {
      xi = x(i);
      yi = y(i);
      if (grid.periodic_x) x(i) = xi = CellGrid::wrap(xi, grid.x0, grid.length_x);
      if (grid.periodic_y) y(i) = yi = CellGrid::wrap(yi, grid.y0, grid.length_y);
    }
    // NaN positions fail the inside() test too and are reported here.
    if (!grid.inside(xi, yi)) ++outside;
    const int cell = (xi == xi && yi == yi) ? grid.cell_of(xi, yi) : 0;
    const bool solid = segments > 1 && kind(i) != static_cast<int>(ParticleKind::fluid);
    const int key = solid ? cell + grid.num_cells() : cell;
    keys(i) = key;
    Kokkos::atomic_add(&count(key), 1);  // atomic_increment is deprecated in Kokkos 4
  }
};

template <class MemorySpace>
struct FirstOutside {
  CellGrid grid;
  Kokkos::View<const Real*, MemorySpace> x, y;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, int& first) const {
    if (!grid.inside(x(i), y(i)) && i < first) first = i;
  }
};

template <class MemorySpace>
struct ExclusiveScanCounts {
  Kokkos::View<int*, MemorySpace> count, begin;
  int num_cells;
  KOKKOS_INLINE_FUNCTION void operator()(const int c, int& running, const bool final) const {
    const int n = c < num_cells ? count(c) : 0;
    if (final) begin(c) = running;
    running += n;
  }
};

template <class MemorySpace>
struct FillCells {
  Kokkos::View<int*, MemorySpace> keys, cursor, begin, particles;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const int key = keys(i);
    const int slot = Kokkos::atomic_fetch_add(&cursor(key), 1);
    particles(begin(key) + slot) = i;
  }
};

// Insertion sort of each cell's indices: restores a thread-independent order after the fill.
template <class MemorySpace>
struct SortInsideCells {
  Kokkos::View<int*, MemorySpace> begin, particles;
  KOKKOS_INLINE_FUNCTION void operator()(const int c) const {
    const int lo = begin(c), hi = begin(c + 1);
    for (int k = lo + 1; k < hi; ++k) {
      const int v = particles(k);
      int m = k - 1;
      while (m >= lo && particles(m) > v) {
        particles(m + 1) = particles(m);
        --m;
      }
      particles(m + 1) = v;
    }
  }
};

template <class MemorySpace>
struct MaxDisplacement {
  Kokkos::View<const Real*, MemorySpace> x, y, bx, by;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, Real& m) const {
    const Real dx = x(i) - bx(i), dy = y(i) - by(i), d2 = dx * dx + dy * dy;
    // NaN fails every comparison: map it to +inf, so a diverged particle forces a rebuild,
    // whose check names it.
    const Real v = d2 == d2 ? d2 : Real(HUGE_VAL);
    if (v > m) m = v;
  }
};

template <class MemorySpace>
struct SetIdentity {
  Kokkos::View<int*, MemorySpace> particles;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const { particles(i) = i; }
};

}  // namespace detail

template <class ExecSpace>
void CellList<ExecSpace>::ensure_capacity(int num_cells, int num_particles) {
  if (static_cast<int>(cell_count_.extent(0)) < num_cells) {
    cell_count_ = IntView("capsph::cell_count", num_cells);
  }
  if (static_cast<int>(cell_begin_.extent(0)) != num_cells + 1) {
    cell_begin_ = IntView("capsph::cell_begin", num_cells + 1);
  }
  if (static_cast<int>(keys_.extent(0)) != num_particles) {
    keys_ = IntView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "capsph::cell_keys"),
                    num_particles);
    cell_particles_ = IntView(
        Kokkos::view_alloc(Kokkos::WithoutInitializing, "capsph::cell_particles"), num_particles);
  }
}

template <class ExecSpace>
CellListReport CellList<ExecSpace>::build(const CellGrid& grid,
                                          ParticleState<memory_space>& state) {
  return build_segments(grid, state, 1, {}, {});
}

template <class ExecSpace>
CellListReport CellList<ExecSpace>::build_by_kind(const CellGrid& grid,
                                                  ParticleState<memory_space>& state) {
  return build_segments(grid, state, 2, {}, {});
}

template <class ExecSpace>
void CellList<ExecSpace>::rebin_by_kind(const CellGrid& grid, ParticleState<memory_space>& state,
                                        const Kokkos::View<const Real*, memory_space>& binned_x,
                                        const Kokkos::View<const Real*, memory_space>& binned_y) {
  build_segments(grid, state, 2, binned_x, binned_y);
}

template <class ExecSpace>
Real CellList<ExecSpace>::max_displacement(const ParticleState<memory_space>& state) const {
  Real max2 = 0;
  Kokkos::parallel_reduce(
      "capsph::max_displacement", Kokkos::RangePolicy<ExecSpace>(0, state.size()),
      detail::MaxDisplacement<memory_space>{state.x, state.y, binned_x_, binned_y_},
      Kokkos::Max<Real>(max2));
  return std::sqrt(max2);
}

template <class ExecSpace>
CellListView<typename ExecSpace::memory_space> CellList<ExecSpace>::view() const {
  return {grid_, cell_begin_, cell_particles_, binned_y_, skin_ / 2};
}

template <class ExecSpace>
CellListView<typename ExecSpace::memory_space> CellList<ExecSpace>::view(Segment segment) const {
  // A list of one segment has no solid segment: its "solid" view is an empty range at the end.
  const int cells = grid_.num_cells(), s = segments_ > 1 ? static_cast<int>(segment) : 0;
  return {grid_, Kokkos::subview(cell_begin_, Kokkos::make_pair(s * cells, (s + 1) * cells + 1)),
          cell_particles_, binned_y_, skin_ / 2};
}

template <class ExecSpace>
CellListReport CellList<ExecSpace>::build_segments(
    const CellGrid& grid, ParticleState<memory_space>& state, const int segments,
    const Kokkos::View<const Real*, memory_space>& bx,
    const Kokkos::View<const Real*, memory_space>& by) {
  Kokkos::Profiling::pushRegion("capsph::CellList::build");
  grid_ = grid;
  segments_ = segments;
  const int n = static_cast<int>(state.size());
  const int num_cells = segments * grid.num_cells();
  ensure_capacity(num_cells, n);

  auto count = Kokkos::subview(cell_count_, Kokkos::make_pair(0, num_cells));
  Kokkos::deep_copy(ExecSpace(), count, 0);

  CellListReport report;
  Kokkos::parallel_reduce(
      "capsph::cell_keys", Kokkos::RangePolicy<ExecSpace>(0, n),
      detail::AssignCellKeys<memory_space>{grid, state.x, state.y, keys_, cell_count_, state.kind,
                                           segments, bx, by},
      report.outside_count);
  if (report.outside_count > 0) {  // only on the way to an error: a second pass is fine
    int first = n;
    Kokkos::parallel_reduce("capsph::cell_first_outside", Kokkos::RangePolicy<ExecSpace>(0, n),
                            detail::FirstOutside<memory_space>{grid, state.x, state.y},
                            Kokkos::Min<int>(first));
    report.first_outside = first;
  }

  Kokkos::parallel_scan(
      "capsph::cell_offsets", Kokkos::RangePolicy<ExecSpace>(0, num_cells + 1),
      detail::ExclusiveScanCounts<memory_space>{cell_count_, cell_begin_, num_cells});
  Kokkos::deep_copy(ExecSpace(), count, 0);  // reused as the fill cursor
  Kokkos::parallel_for(
      "capsph::cell_fill", Kokkos::RangePolicy<ExecSpace>(0, n),
      detail::FillCells<memory_space>{keys_, cell_count_, cell_begin_, cell_particles_});
  Kokkos::parallel_for("capsph::cell_sort", Kokkos::RangePolicy<ExecSpace>(0, num_cells),
                       detail::SortInsideCells<memory_space>{cell_begin_, cell_particles_});
  // Where the particles were binned, in their current order (reorder() permutes it with them).
  if (static_cast<int>(binned_x_.extent(0)) != n) {
    binned_x_ = Kokkos::View<Real*, memory_space>(
        Kokkos::view_alloc(Kokkos::WithoutInitializing, "capsph::binned_x"), n);
    binned_y_ = Kokkos::View<Real*, memory_space>(
        Kokkos::view_alloc(Kokkos::WithoutInitializing, "capsph::binned_y"), n);
  }
  if (bx.extent(0) > 0) {
    Kokkos::deep_copy(ExecSpace(), binned_x_, bx);
    Kokkos::deep_copy(ExecSpace(), binned_y_, by);
  } else {
    Kokkos::deep_copy(ExecSpace(), binned_x_, state.x);
    Kokkos::deep_copy(ExecSpace(), binned_y_, state.y);
  }
  ExecSpace().fence();
  Kokkos::Profiling::popRegion();
  return report;
}

template <class ExecSpace>
void CellList<ExecSpace>::reorder(ParticleState<memory_space>& state) {
  Kokkos::Profiling::pushRegion("capsph::CellList::reorder");
  permuter_.apply(state, cell_particles_);
  // The positions did not change since the build: the permuted state holds the binned ones.
  Kokkos::deep_copy(ExecSpace(), binned_x_, state.x);
  Kokkos::deep_copy(ExecSpace(), binned_y_, state.y);
  Kokkos::parallel_for("capsph::cell_identity",
                       Kokkos::RangePolicy<ExecSpace>(0, cell_particles_.extent(0)),
                       detail::SetIdentity<memory_space>{cell_particles_});
  ExecSpace().fence();
  Kokkos::Profiling::popRegion();
}

template <class ExecSpace>
double CellList<ExecSpace>::bytes_per_particle(std::size_t n) const {
  const double per_particle_arrays = 2 * sizeof(int) + 2 * sizeof(Real);  // keys, cell_particles,
                                                                          // binned x and y
  const double shared =
      (cell_count_.extent(0) + cell_begin_.extent(0)) * sizeof(int) + permuter_.scratch_bytes();
  return per_particle_arrays + (n > 0 ? shared / n : 0.0);
}

}  // namespace capsph
