#pragma once
// Fluid accelerations from the SPH pair sums: symmetric pressure gradient (Monaghan 1992),
// Monaghan artificial viscosity, Morris (1997) laminar viscosity, plus the body force.
//
//   dv_i/dt = -sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij
//             + sum_j m_j (mu_i + mu_j) (r_ij . grad_i W_ij) v_ij / (rho_i rho_j (r^2 + 0.01 h^2))
//             + g
//
// The viscosity terms are compile-time policies: a scene without one compiles a loop without
// it (no branch per pair). Solid particles enter the sums with their summation density,
// EOS pressure and prescribed velocity (so walls push back), and get no acceleration.
// Every pair term is antisymmetric bit for bit, so total momentum is conserved to round-off.
#include "forces/partner_data.hpp"
#include "neighbours/pair_loop.hpp"

namespace capsph {

// What a viscosity policy sees of one pair, in the pair arithmetic S (double, or float in mixed
// and float precision). Policies compute without branches (selects), so the pair loop
// vectorises.
template <class S>
struct PairState {
  PairIndex i, j;
  S rx, ry, r2;     // r_ij = x_i - x_j
  S vx, vy;         // v_ij = v_i - v_j
  S gx, gy;         // grad_i W_ij
  S rho_i, rho_j;
  S c_i, c_j;       // sound speeds
  S mu_i, mu_j;     // dynamic viscosities
  S fluid_i, fluid_j;  // 1 for a fluid particle, 0 for a solid
};

struct NoViscosity {
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S artificial(const PairState<S>&) const {
    return 0;
  }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION void laminar(const PairState<S>&, S, S&, S&) const {}
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION void laminar_pair(const PairState<S>&, S, S, S&, S&, S&, S&) const {}
};

// Monaghan: Pi_ij = (-alpha cbar mu_ij + beta mu_ij^2)/rhobar when v_ij.r_ij < 0,
// mu_ij = h v_ij.r_ij/(r^2 + 0.01 h^2).
struct ArtificialViscosity {
  Real alpha, beta, h;
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S artificial(const PairState<S>& s) const {
    const S vr = s.vx * s.rx + s.vy * s.ry;
    // mu = hv/d: (-alpha cbar mu + beta mu^2)/rhobar = hv (beta hv - alpha cbar d)/(d^2 rhobar),
    // one division instead of two.
    const S hv = S(h) * vr, d = s.r2 + S(Real(0.01) * h * h);
    const S cbar = S(0.5) * (s.c_i + s.c_j);
    const S rhobar = S(0.5) * (s.rho_i + s.rho_j);
    // Multiplied by the approach test rather than selected: GCC 12 does not vectorise the select.
    return S(vr < 0) * hv * (S(beta) * hv - S(alpha) * cbar * d) / (d * d * rhobar);
  }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION void laminar(const PairState<S>&, S, S&, S&) const {}
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION void laminar_pair(const PairState<S>&, S, S, S&, S&, S&, S&) const {}
};

// Morris et al. 1997, eq. (8). Adds m_j * (...) v_ij to (ax, ay).
// No-slip walls (Morris 1997, section 3.3): a wall particle B at depth d_B below the wall
// surface acts on fluid particle A, at distance d_A above it, with the extrapolated velocity
// that vanishes on the surface: v_AB = beta (v_A - v_B), beta = min(beta_max, 1 + d_B/d_A).
// Without it the no-slip plane sits about half a spacing inside the wall. Morris caps beta at
// 1.5; with the first wall layer half a spacing below the surface the first fluid row needs
// beta = 2 (first layer) to 4 (second), and the 1.5 cap leaves a measured 3 % slip in the
// Poiseuille test, so the cap here is 4 (0.3 % at t = 0.1 s, 1.1 % at steady state).
// solid_coupling scales the pairs with a solid: 1 for no-slip walls, 0 for free-slip walls
// (docs/walls.md), whose solids then exert no viscous stress at all.
template <class MemorySpace>
struct LaminarViscosity {
  Real h;
  Kokkos::View<const Real*, MemorySpace> surface_nx, surface_ny, surface_depth;
  Real solid_coupling = 1;
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S artificial(const PairState<S>&) const {
    return 0;
  }
  // (mu_i + mu_j) (r_ij . grad_i W_ij) / (rho_i rho_j (r^2 + 0.01 h^2)): symmetric in i, j.
  // The coupling factor is exactly 1 for a fluid pair, so it changes no bit of one.
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S pair_coefficient(const PairState<S>& s) const {
    const S rdotg = s.rx * s.gx + s.ry * s.gy;
    const S both_fluid = s.fluid_i * s.fluid_j;
    const S coupling = both_fluid + (1 - both_fluid) * S(solid_coupling);
    return (s.mu_i + s.mu_j) * rdotg / (s.rho_i * s.rho_j * (s.r2 + S(Real(0.01) * h * h))) *
           coupling;
  }
  // beta of a particle at separation r from wall particle `wall` (r = x_particle - x_wall);
  // 1 when `wall` is a fluid particle (depth 0).
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S beta(const PairIndex wall, const S rx, const S ry) const {
    constexpr S beta_max = S(4);
    const S depth = S(surface_depth(wall));
    const S d = rx * S(surface_nx(wall)) + ry * S(surface_ny(wall)) - depth;
    const S beta_wall = d > depth / (beta_max - 1) ? 1 + depth / d : beta_max;
    return depth > 0 ? beta_wall : S(1);
  }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION void laminar(const PairState<S>& s, S mj, S& ax, S& ay) const {
    const S coef = mj * pair_coefficient(s);
    // Wall particles (depth > 0) extrapolate; fluid ones (depth 0) take beta = 1.
    const S b = beta(s.j, s.rx, s.ry);
    ax += coef * b * s.vx;
    ay += coef * b * s.vy;
  }
  // Both sides of a pair at once (the symmetric sweep): i takes beta from j's wall data and
  // j from i's; v_ji = -v_ij.
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION void laminar_pair(const PairState<S>& s, S mi, S mj, S& aix, S& aiy,
                                           S& ajx, S& ajy) const {
    const S coef = pair_coefficient(s);
    const S to_i = mj * coef * beta(s.j, s.rx, s.ry), to_j = mi * coef * beta(s.i, -s.rx, -s.ry);
    aix += to_i * s.vx;
    aiy += to_i * s.vy;
    ajx -= to_j * s.vx;
    ajy -= to_j * s.vy;
  }
};

template <class MemorySpace>
struct ArtificialAndLaminarViscosity {
  ArtificialViscosity av;
  LaminarViscosity<MemorySpace> lv;
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S artificial(const PairState<S>& s) const {
    return av.artificial(s);
  }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION void laminar(const PairState<S>& s, S mj, S& ax, S& ay) const {
    lv.laminar(s, mj, ax, ay);
  }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION void laminar_pair(const PairState<S>& s, S mi, S mj, S& aix, S& aiy,
                                           S& ajx, S& ajy) const {
    lv.laminar_pair(s, mi, mj, aix, aiy, ajx, ajy);
  }
};

// S: the arithmetic of the pair sums (double, or float in mixed and float precision).
template <class Kernel, class Viscosity, class MemorySpace, class S = Real>
struct FluidForces {
  using RealView = Kokkos::View<Real*, MemorySpace>;
  using ConstRealView = Kokkos::View<const Real*, MemorySpace>;

  Kernel kernel;
  Viscosity viscosity;
  CellListView<MemorySpace> cells;
  PartnerData<MemorySpace> partners;  // sound speed, viscosity, fluid or not
  RealView x, y;
  ConstRealView vx, vy, rho, p, mass;
  RealView ax, ay;
  Real gravity_x, gravity_y;
  bool include_solids;  // false with repulsive walls: solids act only through wall forces

  // What a pair loop's walker w (with i, vxi, vyi, rho_i, c_i, mu_i of its particle) and
  // candidate j at separation d give a viscosity policy.
  template <class Walk>
  KOKKOS_FORCEINLINE_FUNCTION PairState<S> pair_state(const Walk& w, const PairIndex j,
                                                      const Separation<S>& d) const {
    const S gf = kernel.gradient_factor_sq(d.r2);
    return {w.i,
            j,
            d.rx,
            d.ry,
            d.r2,
            S(w.vxi - vx(j)),
            S(w.vyi - vy(j)),
            d.rx * gf,
            d.ry * gf,
            w.rho_i,
            S(rho(j)),
            w.c_i,
            S(partners.sound_speed(j)),
            w.mu_i,
            S(partners.viscosity(j)),
            w.fluid_i,
            S(partners.fluid(j))};
  }
  // The partner fluid flags above which particle i takes its share of a pair: a fluid i takes
  // from fluid partners (flag 1 > 0.5), and from solid ones (0 > -1) when solids are in the
  // sums; a solid i takes nothing (no flag exceeds 2). A per-lane compare of doubles: loop-
  // invariant bools in the block cost GCC 12 some forty scalar instructions per block to spread
  // into vector masks.
  KOKKOS_INLINE_FUNCTION Real taking_above(const bool i_fluid) const {
    return !i_fluid ? Real(2) : (include_solids ? Real(-1) : Real(0.5));
  }
  // P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij (w.p_term_i: P_i/rho_i^2).
  template <class Walk>
  KOKKOS_FORCEINLINE_FUNCTION S pressure_term(const Walk& w, const PairState<S>& s) const {
    return w.p_term_i + S(p(s.j)) / (s.rho_j * s.rho_j) + viscosity.artificial(s);
  }

  // Sums the candidate runs, one accumulator pair per vector lane (pair_loop.hpp); the state is
  // in the list's cell order.
  struct Sum : LaneWalk<Sum> {
    const FluidForces& f;
    int i;
    Real xi, yi, vxi, vyi;
    S cutoff2, rho_i, p_term_i, c_i, mu_i, fluid_i;
    Real i_takes_above;  // taking_above(): partners count when their fluid flag exceeds it
    S lane_ax[simd_lanes] = {}, lane_ay[simd_lanes] = {};

    KOKKOS_FORCEINLINE_FUNCTION void term(const PairIndex j, const int lane, const bool valid) {
      const Separation<S> d = separation<S>(*this, xi, yi, f.x, f.y, j);
      // & and |, not && and ||: no branches, so the block vectorises.
      const bool counts =
          valid & (d.r2 < cutoff2) & (j != i) & (f.partners.fluid(j) > i_takes_above);
      const PairState<S> s = f.pair_state(*this, j, d);
      const S mj = S(f.mass(j));
      const S pij = f.pressure_term(*this, s);
      S pair_ax = -mj * pij * s.gx, pair_ay = -mj * pij * s.gy;
      f.viscosity.laminar(s, mj, pair_ax, pair_ay);
      lane_ax[lane] += counts ? pair_ax : S(0);
      lane_ay[lane] += counts ? pair_ay : S(0);
    }
  };

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    if (partners.fluid(i) == 0) {
      ax(i) = 0;
      ay(i) = 0;
      return;
    }
    const Real rho_i = rho(i);
    const Real support = kernel.support();
    Sum sum{{static_cast<int>(x.extent(0))},
            *this,
            i,
            x(i),
            y(i),
            vx(i),
            vy(i),
            S(support * support),
            S(rho_i),
            S(p(i) / (rho_i * rho_i)),
            S(partners.sound_speed(i)),
            S(partners.viscosity(i)),
            S(1),
            taking_above(true)};
    for_each_candidate_range(cells, x(i), y(i), support, sum);
    ax(i) = sum_lanes(sum.lane_ax) + gravity_x;
    ay(i) = sum_lanes(sum.lane_ay) + gravity_y;
  }
};

}  // namespace capsph
