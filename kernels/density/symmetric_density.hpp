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
    S w_lane[simd_lanes] = {};     // the block's kernel values
    S give_lane[simd_lanes] = {};  // and j's shares, m_i W

    // The kernel values alone: with the sums in the same loop GCC 12 does not vectorise it.
    // Kernels are zero at and beyond their support, so only the lanes past the run need a mask.
    KOKKOS_FORCEINLINE_FUNCTION void term(const PairIndex j, const int lane, const bool) {
      const S w = f.kernel.value_sq(separation<S>(*this, xi, yi, f.x, f.y, j).r2);
      w_lane[lane] = w;
      give_lane[lane] = m_i * w;
    }
    KOKKOS_FORCEINLINE_FUNCTION void give(const PairIndex j, const int lane, const bool inside) {
      // Outside the condition: the reads of what no sweep writes and the address of rho_j, so
      // that GCC 12 if-converts the rest into masked loads and stores (for_each_lane_giving).
      const S w = w_lane[lane];
      // The product before the select: under it, GCC 12 would load mass(j) conditionally and
      // then fail to vectorise that masked load of the View's data pointer.
      const S mass_w = S(f.mass(j)) * w;
      const S from_j = f.contributes(j) ? mass_w : S(0);
      Real& rho_j = f.rho(j);
      if (inside) {
        lane_sum[lane] += from_j;
        rho_j += Real(give_lane[lane]);
      }
    }
  };

  S self_value;  // W(0), evaluated once: an exponential per particle is 1.7 % of a step

  // The self term m_i W(0) of every contributing particle, before the sweeps.
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const SymmetricDensity& f = *this;
    f.rho(i) = f.contributes(i) ? Real(S(f.mass(i)) * self_value) : Real(0);
  }

  KOKKOS_INLINE_FUNCTION void row(const int r) const {
    const SymmetricDensity& f = *this;
    const int nx = f.cells.grid.nx, end = f.cells.cell_begin((r + 1) * nx);
    const Real support = f.kernel.support();
    for (int i = f.cells.cell_begin(r * nx); i < end; ++i) {
      Pairs pairs{{static_cast<int>(f.x.extent(0))}, f, f.x(i), f.y(i),
                  f.contributes(i) ? S(f.mass(i)) : S(0)};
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
                               State& state, const Contributes& contributes = {}) {
  using Functor = SymmetricDensity<Kernel, typename ExecSpace::memory_space, Contributes, S>;
  const Functor density{{kernel, cells, state.x, state.y, state.mass, state.rho, contributes},
                        kernel.value_sq(S(0))};
  Kokkos::parallel_for("capsph::density_self", Kokkos::RangePolicy<ExecSpace>(0, state.size()),
                       density);
  sweep_rows_in_phases<ExecSpace>("capsph::density", cells.grid, kernel.support(), density);
}

}  // namespace capsph
