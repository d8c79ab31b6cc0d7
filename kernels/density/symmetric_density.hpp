#pragma once
// Summation density, rho_i = sum_j m_j W(r_ij, h), with each pair's kernel value computed once
// and given to both particles (neighbours/row_phases.hpp): half the kernel evaluations of the
// gather loop (summation_density.hpp), the same sums in another order.
#include "density/summation_density.hpp"
#include "neighbours/row_phases.hpp"

namespace capsph {

// S: the arithmetic of the pair sums (double, or float in mixed and float precision).
// The state is in the list's cell order; row(r) needs the rho of rows r .. r + rows_ahead
// holding what earlier phases gave them (operator() sets the self terms first).
// The members are those of the gather functor, SummationDensity.
template <class Kernel, class MemorySpace, class Contributes = AllParticlesContribute,
          class S = Real>
struct SymmetricDensity : SummationDensity<Kernel, MemorySpace, Contributes, S> {
  struct Pairs : GivingLaneWalk<Pairs> {
    const SymmetricDensity& f;
    Real xi, yi;
    S m_i;  // 0 when i does not contribute: a select on a bool here stops the vectorisation
    S lane_sum[simd_lanes] = {};
    S w_lane[simd_lanes] = {};  // the block's kernel values

    // The kernel values alone: with the sums in the same loop GCC 12 does not vectorise it.
    // Kernels are zero at and beyond their support, so only the lanes past the run need a mask.
    KOKKOS_FORCEINLINE_FUNCTION void term(const int j, const int lane, const bool) {
      w_lane[lane] = f.kernel.value_sq(separation<S>(*this, xi, yi, f.x, f.y, j).r2);
    }
    KOKKOS_FORCEINLINE_FUNCTION void give(const int j, const int lane) {
      const S w = w_lane[lane];
      lane_sum[lane] += f.contributes(f.kind, j) ? S(f.mass(j)) * w : S(0);
      f.rho(j) += Real(m_i * w);
    }
  };

  // The self term m_i W(0) of every contributing particle, before the sweeps.
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const SymmetricDensity& f = *this;
    f.rho(i) = f.contributes(f.kind, i) ? Real(S(f.mass(i)) * f.kernel.value_sq(S(0))) : Real(0);
  }

  KOKKOS_INLINE_FUNCTION void row(const int r) const {
    const SymmetricDensity& f = *this;
    const int nx = f.cells.grid.nx, end = f.cells.cell_begin((r + 1) * nx);
    const Real support = f.kernel.support();
    for (int i = f.cells.cell_begin(r * nx); i < end; ++i) {
      Pairs pairs{{static_cast<int>(f.x.extent(0))}, f, f.x(i), f.y(i),
                  f.contributes(f.kind, i) ? S(f.mass(i)) : S(0)};
      for_each_forward_range(f.cells, i, f.x(i), f.y(i), support, pairs);
      f.rho(i) += Real(sum_lanes(pairs.lane_sum));
    }
  }
};

// Fills state.rho for particles [0, n) with the symmetric sweep; the state must be in the
// list's cell order (CellList::reorder after build).
template <class ExecSpace, class S = Real, class Contributes = AllParticlesContribute,
          class Kernel, class State>
void compute_symmetric_density(const Kernel& kernel,
                               const CellListView<typename ExecSpace::memory_space>& cells,
                               State& state) {
  using Functor = SymmetricDensity<Kernel, typename ExecSpace::memory_space, Contributes, S>;
  const Functor density{{kernel, cells, state.x, state.y, state.mass, state.rho, state.kind, {}}};
  Kokkos::parallel_for("capsph::density_self", Kokkos::RangePolicy<ExecSpace>(0, state.size()),
                       density);
  sweep_rows_in_phases<ExecSpace>("capsph::density", cells.grid, kernel.support(), density);
}

}  // namespace capsph
