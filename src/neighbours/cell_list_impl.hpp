#pragma once
// Implementation of CellList (included by cell_list.hpp).
#include "core/kokkos_compat.hpp"

namespace capsph {

namespace detail {

template <class MemorySpace>
struct AssignCellKeys {
  using RealView = Kokkos::View<Real*, MemorySpace>;
  CellGrid grid;
  RealView x, y;
  Kokkos::View<int*, MemorySpace> keys, count;

  // Reduces the number of particles beyond a bounded side of the domain.
  KOKKOS_INLINE_FUNCTION void operator()(const int i, int& outside) const {
    Real xi = x(i), yi = y(i);
    if (grid.periodic_x) x(i) = xi = CellGrid::wrap(xi, grid.x0, grid.length_x);
    if (grid.periodic_y) y(i) = yi = CellGrid::wrap(yi, grid.y0, grid.length_y);
    // NaN positions fail the inside() test too and are reported here.
    if (!grid.inside(xi, yi)) ++outside;
    const int key = (xi == xi && yi == yi) ? grid.cell_of(xi, yi) : 0;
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
  Kokkos::Profiling::pushRegion("capsph::CellList::build");
  grid_ = grid;
  const int n = static_cast<int>(state.size());
  const int num_cells = grid.num_cells();
  ensure_capacity(num_cells, n);

  auto count = Kokkos::subview(cell_count_, Kokkos::make_pair(0, num_cells));
  Kokkos::deep_copy(ExecSpace(), count, 0);

  CellListReport report;
  Kokkos::parallel_reduce(
      "capsph::cell_keys", Kokkos::RangePolicy<ExecSpace>(0, n),
      detail::AssignCellKeys<memory_space>{grid, state.x, state.y, keys_, cell_count_},
      report.outside_count);
  if (report.outside_count > 0) {  // only on the way to an error: a second pass is fine
    int first = n;
    Kokkos::parallel_reduce("capsph::cell_first_outside", Kokkos::RangePolicy<ExecSpace>(0, n),
                            detail::FirstOutside<memory_space>{grid, state.x, state.y},
                            Kokkos::Min<int>(first));
    report.first_outside = first;
  }

  Kokkos::parallel_scan("capsph::cell_offsets", Kokkos::RangePolicy<ExecSpace>(0, num_cells + 1),
                        detail::ExclusiveScanCounts<memory_space>{cell_count_, cell_begin_,
                                                                  num_cells});
  Kokkos::deep_copy(ExecSpace(), count, 0);  // reused as the fill cursor
  Kokkos::parallel_for("capsph::cell_fill", Kokkos::RangePolicy<ExecSpace>(0, n),
                       detail::FillCells<memory_space>{keys_, cell_count_, cell_begin_,
                                                       cell_particles_});
  Kokkos::parallel_for("capsph::cell_sort", Kokkos::RangePolicy<ExecSpace>(0, num_cells),
                       detail::SortInsideCells<memory_space>{cell_begin_, cell_particles_});
  ExecSpace().fence();
  Kokkos::Profiling::popRegion();
  return report;
}

template <class ExecSpace>
void CellList<ExecSpace>::reorder(ParticleState<memory_space>& state) {
  Kokkos::Profiling::pushRegion("capsph::CellList::reorder");
  permuter_.apply(state, cell_particles_);
  Kokkos::parallel_for("capsph::cell_identity",
                       Kokkos::RangePolicy<ExecSpace>(0, cell_particles_.extent(0)),
                       detail::SetIdentity<memory_space>{cell_particles_});
  ExecSpace().fence();
  Kokkos::Profiling::popRegion();
}

template <class ExecSpace>
double CellList<ExecSpace>::bytes_per_particle(std::size_t n) const {
  const double per_particle_arrays = 2 * sizeof(int);  // keys, cell_particles
  const double shared = (cell_count_.extent(0) + cell_begin_.extent(0)) * sizeof(int) +
                        permuter_.scratch_bytes();
  return per_particle_arrays + (n > 0 ? shared / n : 0.0);
}

}  // namespace capsph
