#pragma once
// Summation density, rho_i = sum_j m_j W(r_ij, h) (physics.md section 1), gathered per particle.
//
// `Contributes` chooses which neighbours count (e.g. all particles, or fluid only near a free
// surface), as a cheap policy with an inline test per pair.
#include "neighbours/pair_loop.hpp"

namespace capsph {

// Every particle in range contributes, fluid and solid alike.
struct AllParticlesContribute {
  KOKKOS_FORCEINLINE_FUNCTION bool operator()(PairIndex) const { return true; }
};

// S: the arithmetic of the pair sums (double, or float in mixed and float precision).
template <class Kernel, class MemorySpace, class Contributes = AllParticlesContribute,
          class S = Real>
struct SummationDensity {
  using RealView = Kokkos::View<Real*, MemorySpace>;

  Kernel kernel;
  CellListView<MemorySpace> cells;
  RealView x, y, mass, rho;
  Contributes contributes;

  // Sums the candidate runs, one accumulator per vector lane (pair_loop.hpp); the state is in
  // the list's cell order.
  struct Sum : LaneWalk<Sum> {
    const SummationDensity& f;
    Real xi, yi;
    S cutoff2;
    S lane_sum[simd_lanes] = {};

    KOKKOS_FORCEINLINE_FUNCTION void term(const PairIndex j, const int lane, const bool valid) {
      const Separation<S> d = separation<S>(*this, xi, yi, f.x, f.y, j);
      const S w = S(f.mass(j)) * f.kernel.value_sq(d.r2);
      // & rather than &&: no branch, so the block vectorises.
      lane_sum[lane] += (valid & (d.r2 < cutoff2) & f.contributes(j)) ? w : S(0);
    }
  };

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const Real support = kernel.support();
    Sum sum{{static_cast<int>(x.extent(0))}, *this, x(i), y(i), S(support * support)};
    for_each_candidate_range(cells, x(i), y(i), support, sum);
    rho(i) = sum_lanes(sum.lane_sum);
  }
};

// Fills state.rho for particles [0, n) by summation over the cell list; the state must be in
// the list's cell order (CellList::reorder after build).
template <class ExecSpace, class Kernel, class State>
void compute_summation_density(const Kernel& kernel,
                               const CellListView<typename ExecSpace::memory_space>& cells,
                               State& state) {
  using Functor = SummationDensity<Kernel, typename ExecSpace::memory_space>;
  Kokkos::parallel_for("capsph::density", Kokkos::RangePolicy<ExecSpace>(0, state.size()),
                       Functor{kernel, cells, state.x, state.y, state.mass, state.rho, {}});
}

}  // namespace capsph
