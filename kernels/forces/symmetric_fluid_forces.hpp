#pragma once
// The fluid accelerations of fluid_forces.hpp with each pair term computed once and given to
// both particles (neighbours/row_phases.hpp): half the pair evaluations of the gather loop, the
// same sums in another order. The pressure and artificial-viscosity term of a pair is
// P_ij grad_i W_ij; i takes -m_j of it and j takes +m_i (grad_j W_ji = -grad_i W_ij), so total
// momentum is conserved to the rounding of the products alone.
#include "forces/fluid_forces.hpp"
#include "neighbours/row_phases.hpp"

namespace capsph {

// S: the arithmetic of the pair sums (double, or float in mixed and float precision).
// The state is in the list's cell order.
// The members are those of the gather functor, FluidForces.
template <class Kernel, class Viscosity, class MemorySpace, class S = Real>
struct SymmetricFluidForces : FluidForces<Kernel, Viscosity, MemorySpace, S> {
  struct Pairs : GivingLaneWalk<Pairs> {
    const SymmetricFluidForces& f;
    int i;
    Real xi, yi, vxi, vyi;
    S cutoff2, rho_i, p_term_i, c_i, mu_i, fluid_i, m_i;
    Real i_takes_above;  // taking_above(): i takes its share when the partner's flag exceeds it
    S lane_ax[simd_lanes] = {}, lane_ay[simd_lanes] = {};
    S give_x[simd_lanes] = {}, give_y[simd_lanes] = {};  // j's share of the block's pairs

    KOKKOS_FORCEINLINE_FUNCTION void term(const PairIndex j, const int lane, const bool valid) {
      const Separation<S> d = separation<S>(*this, xi, yi, f.x, f.y, j);
      const Real j_fluid = f.partners.fluid(j);
      // & and |, not && and ||: no branches, so the block vectorises. Solids get nothing; row()
      // skips a solid i when solids are not in the sums, so j's share needs only j to be fluid.
      const bool in = valid & (d.r2 < cutoff2);
      const bool to_i = in & (j_fluid > i_takes_above);
      const bool to_j = in & (j_fluid > Real(0.5));
      const PairState<S> s = f.pair_state(*this, j, d);
      const S mj = S(f.mass(j));
      const S pij = f.pressure_term(*this, s);
      const S px = pij * s.gx, py = pij * s.gy;
      S aix = -mj * px, aiy = -mj * py, ajx = m_i * px, ajy = m_i * py;
      f.viscosity.laminar_pair(s, m_i, mj, aix, aiy, ajx, ajy);
      lane_ax[lane] += to_i ? aix : S(0);
      lane_ay[lane] += to_i ? aiy : S(0);
      // Selected, not multiplied by the mask: a solid without density (fluid-only density sums)
      // has an infinite pressure term.
      give_x[lane] = to_j ? ajx : S(0);
      give_y[lane] = to_j ? ajy : S(0);
    }
    KOKKOS_FORCEINLINE_FUNCTION void give(const PairIndex j, const int lane,
                                          const bool inside) const {
      Real &ax_j = f.ax(j), &ay_j = f.ay(j);  // the addresses unconditionally
      if (inside) {
        ax_j += Real(give_x[lane]);
        ay_j += Real(give_y[lane]);
      }
    }
  };

  // Gravity on fluid particles, zero on solids, before the sweeps.
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const SymmetricFluidForces& f = *this;
    const bool fluid = f.partners.fluid(i) != 0;
    f.ax(i) = fluid ? f.gravity_x : Real(0);
    f.ay(i) = fluid ? f.gravity_y : Real(0);
  }

  KOKKOS_INLINE_FUNCTION void row(const int r) const {
    const SymmetricFluidForces& f = *this;
    const int nx = f.cells.grid.nx, end = f.cells.cell_begin((r + 1) * nx);
    const Real support = f.kernel.support();
    for (int i = f.cells.cell_begin(r * nx); i < end; ++i) {
      const bool i_fluid = f.partners.fluid(i) != 0;
      if (!i_fluid && !f.include_solids) continue;  // its pairs give nothing to anyone
      const Real rho_i = f.rho(i);
      Pairs pairs{{static_cast<int>(f.x.extent(0))},
                  f,
                  i,
                  f.x(i),
                  f.y(i),
                  f.vx(i),
                  f.vy(i),
                  S(support * support),
                  S(rho_i),
                  S(f.p(i) / (rho_i * rho_i)),
                  S(f.partners.sound_speed(i)),
                  S(f.partners.viscosity(i)),
                  S(f.partners.fluid(i)),
                  S(f.mass(i)),
                  f.taking_above(i_fluid)};
      for_each_forward_range(f.cells, i, f.x(i), f.y(i), support, pairs);
      f.ax(i) += Real(sum_lanes(pairs.lane_ax));
      f.ay(i) += Real(sum_lanes(pairs.lane_ay));
    }
  }
};

// One fluid-force evaluation by the symmetric sweep: gravity, then the pair terms.
template <class ExecSpace, class Kernel, class Viscosity, class S>
void compute_symmetric_fluid_forces(
    const SymmetricFluidForces<Kernel, Viscosity, typename ExecSpace::memory_space, S>& forces,
    const std::size_t n) {
  Kokkos::parallel_for("capsph::fluid_forces_start", Kokkos::RangePolicy<ExecSpace>(0, n),
                       forces);
  sweep_rows_in_phases<ExecSpace>("capsph::fluid_forces", forces.cells.grid,
                                  forces.kernel.support(), forces);
}

}  // namespace capsph
