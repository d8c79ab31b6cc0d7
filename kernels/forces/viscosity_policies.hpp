#pragma once
// The viscosity policies of the momentum pair sums (momentum_pairs.hpp; physics.md section 1).
// Each computes without branches (selects), so the pair loops vectorise, and each has two parts:
//   artificial(s)   the Monaghan Pi_ij added to the pressure term (symmetric in i and j)
//   laminar(s, m_i, m_j, to_i, to_j)   adds the Morris term's shares of i and j
// A policy for fluid pairs and one for a fluid's wall partners are chosen apart: a free-slip wall
// takes NoViscosity or ArtificialViscosity alone, a no-slip one the Morris wall extrapolation.
#include "core/types.hpp"
#include "neighbours/pair_loop.hpp"

namespace capsph {

// What a viscosity policy sees of one pair, in the pair arithmetic S (double, or float in mixed
// and float precision).
template <class S>
struct PairState {
  PairIndex j;
  S rx, ry, r2;  // r_ij = x_i - x_j
  S vx, vy;      // v_ij = v_i - v_j
  S gx, gy;      // grad_i W_ij
  S rho_i, rho_j;
  S c_i, c_j;    // sound speeds
  S mu_i, mu_j;  // dynamic viscosities
};

struct NoViscosity {
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S artificial(const PairState<S>&) const {
    return 0;
  }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION void laminar(const PairState<S>&, S, S, S (&)[2], S (&)[2]) const {}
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
  KOKKOS_FORCEINLINE_FUNCTION void laminar(const PairState<S>&, S, S, S (&)[2], S (&)[2]) const {}
};

// (mu_i + mu_j) (r_ij . grad_i W_ij) / (rho_i rho_j (r^2 + 0.01 h^2)): symmetric in i, j.
template <class S>
KOKKOS_FORCEINLINE_FUNCTION S morris_coefficient(const PairState<S>& s, const Real h) {
  const S rdotg = s.rx * s.gx + s.ry * s.gy;
  return (s.mu_i + s.mu_j) * rdotg / (s.rho_i * s.rho_j * (s.r2 + S(Real(0.01) * h * h)));
}

// Morris et al. 1997, eq. (8), between two fluid particles: m_j (...) v_ij to i, -m_i (...) v_ij
// to j.
struct LaminarViscosity {
  Real h;
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S artificial(const PairState<S>&) const {
    return 0;
  }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION void laminar(const PairState<S>& s, S mi, S mj, S (&to_i)[2],
                                           S (&to_j)[2]) const {
    const S coef = morris_coefficient(s, h);
    const S ti = mj * coef, tj = mi * coef;
    to_i[0] += ti * s.vx;
    to_i[1] += ti * s.vy;
    to_j[0] -= tj * s.vx;
    to_j[1] -= tj * s.vy;
  }
};

// The same between a fluid particle and a no-slip wall particle j (Morris 1997, section 3.3):
// wall particle B at depth d_B below the wall surface acts on fluid particle A, at distance d_A
// above it, with the extrapolated velocity that vanishes on the surface: v_AB = beta (v_A - v_B),
// beta = min(beta_max, 1 + d_B/d_A). Without it the no-slip plane sits about half a spacing
// inside the wall. Morris caps beta at 1.5; with the first wall layer half a spacing below the
// surface the first fluid row needs beta = 2 (first layer) to 4 (second), and the 1.5 cap leaves
// a measured 3 % slip in the Poiseuille test, so the cap here is 4 (0.3 % at t = 0.1 s, 1.1 % at
// steady state). A wall particle without surface data (depth 0) takes beta = 1.
template <class MemorySpace>
struct MorrisWallViscosity {
  Real h;
  Kokkos::View<const Real*, MemorySpace> surface_nx, surface_ny, surface_depth;
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S artificial(const PairState<S>&) const {
    return 0;
  }
  // beta of the fluid particle at separation r from wall particle `wall` (r = x_fluid - x_wall).
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S beta(const PairIndex wall, const S rx, const S ry) const {
    constexpr S beta_max = S(4);
    const S depth = S(surface_depth(wall));
    const S d = rx * S(surface_nx(wall)) + ry * S(surface_ny(wall)) - depth;
    const S beta_wall = d > depth / (beta_max - 1) ? 1 + depth / d : beta_max;
    return depth > 0 ? beta_wall : S(1);
  }
  // i is the fluid particle, j the wall's: only i's share matters (solids feel no force).
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION void laminar(const PairState<S>& s, S, S mj, S (&to_i)[2],
                                           S (&)[2]) const {
    const S t = mj * morris_coefficient(s, h) * beta(s.j, s.rx, s.ry);
    to_i[0] += t * s.vx;
    to_i[1] += t * s.vy;
  }
};

// A policy with the views of the state's current order: the wall data are particle fields, which
// every reorder permutes (state/permute.hpp), so a stage binds them at each evaluation. Policies
// without views are returned as they are.
template <class Policy, class State>
Policy bind_to_state(const Policy& policy, const State&) {
  return policy;
}
template <class MemorySpace, class State>
MorrisWallViscosity<MemorySpace> bind_to_state(const MorrisWallViscosity<MemorySpace>& p,
                                               const State& s) {
  return {p.h, s.surface_nx, s.surface_ny, s.surface_depth};
}

// An artificial viscosity with a laminar one (either of the two above).
template <class Laminar>
struct ArtificialAnd {
  ArtificialViscosity av;
  Laminar lv;
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S artificial(const PairState<S>& s) const {
    return av.artificial(s);
  }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION void laminar(const PairState<S>& s, S mi, S mj, S (&to_i)[2],
                                           S (&to_j)[2]) const {
    lv.laminar(s, mi, mj, to_i, to_j);
  }
};
template <class Laminar, class State>
ArtificialAnd<Laminar> bind_to_state(const ArtificialAnd<Laminar>& p, const State& s) {
  return {p.av, bind_to_state(p.lv, s)};
}

}  // namespace capsph
