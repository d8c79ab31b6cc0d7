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
#include "eos/material_params.hpp"
#include "neighbours/pair_loop.hpp"

namespace capsph {

// What a viscosity policy sees of one pair. Policies compute without branches (selects), so
// the pair loop vectorises.
struct PairState {
  int j;
  Real rx, ry, r2;     // r_ij = x_i - x_j
  Real vx, vy;         // v_ij = v_i - v_j
  Real gx, gy;         // grad_i W_ij
  Real rho_i, rho_j;
  Real c_i, c_j;       // sound speeds
  Real mu_i, mu_j;     // dynamic viscosities
};

struct NoViscosity {
  KOKKOS_INLINE_FUNCTION Real artificial(const PairState&) const { return 0; }
  KOKKOS_INLINE_FUNCTION void laminar(const PairState&, Real, Real&, Real&) const {}
};

// Monaghan: Pi_ij = (-alpha cbar mu_ij + beta mu_ij^2)/rhobar when v_ij.r_ij < 0,
// mu_ij = h v_ij.r_ij/(r^2 + 0.01 h^2).
struct ArtificialViscosity {
  Real alpha, beta, h;
  KOKKOS_INLINE_FUNCTION Real artificial(const PairState& s) const {
    const Real vr = s.vx * s.rx + s.vy * s.ry;
    const Real mu = h * vr / (s.r2 + Real(0.01) * h * h);
    const Real cbar = Real(0.5) * (s.c_i + s.c_j);
    const Real rhobar = Real(0.5) * (s.rho_i + s.rho_j);
    // Multiplied by the approach test rather than selected: GCC 12 does not vectorise the select.
    return Real(vr < 0) * (-alpha * cbar * mu + beta * mu * mu) / rhobar;
  }
  KOKKOS_INLINE_FUNCTION void laminar(const PairState&, Real, Real&, Real&) const {}
};

// Morris et al. 1997, eq. (8). Adds m_j * (...) v_ij to (ax, ay).
// No-slip walls (Morris 1997, section 3.3): a wall particle B at depth d_B below the wall
// surface acts on fluid particle A, at distance d_A above it, with the extrapolated velocity
// that vanishes on the surface: v_AB = beta (v_A - v_B), beta = min(beta_max, 1 + d_B/d_A).
// Without it the no-slip plane sits about half a spacing inside the wall. Morris caps beta at
// 1.5; with the first wall layer half a spacing below the surface the first fluid row needs
// beta = 2 (first layer) to 4 (second), and the 1.5 cap leaves a measured 3 % slip in the
// Poiseuille test, so the cap here is 4 (0.3 % at t = 0.1 s, 1.1 % at steady state).
template <class MemorySpace>
struct LaminarViscosity {
  Real h;
  Kokkos::View<const Real*, MemorySpace> surface_nx, surface_ny, surface_depth;
  KOKKOS_INLINE_FUNCTION Real artificial(const PairState&) const { return 0; }
  KOKKOS_INLINE_FUNCTION void laminar(const PairState& s, Real mj, Real& ax, Real& ay) const {
    const Real rdotg = s.rx * s.gx + s.ry * s.gy;
    const Real coef = mj * (s.mu_i + s.mu_j) * rdotg /
                      (s.rho_i * s.rho_j * (s.r2 + Real(0.01) * h * h));
    // Wall particles (depth > 0) extrapolate; fluid ones (depth 0) take beta = 1.
    constexpr Real beta_max = Real(4);
    const Real depth_j = surface_depth(s.j);
    const Real d_i = s.rx * surface_nx(s.j) + s.ry * surface_ny(s.j) - depth_j;
    const Real beta_wall = d_i > depth_j / (beta_max - 1) ? 1 + depth_j / d_i : beta_max;
    const Real beta = depth_j > 0 ? beta_wall : Real(1);
    ax += coef * beta * s.vx;
    ay += coef * beta * s.vy;
  }
};

template <class MemorySpace>
struct ArtificialAndLaminarViscosity {
  ArtificialViscosity av;
  LaminarViscosity<MemorySpace> lv;
  KOKKOS_INLINE_FUNCTION Real artificial(const PairState& s) const { return av.artificial(s); }
  KOKKOS_INLINE_FUNCTION void laminar(const PairState& s, Real mj, Real& ax, Real& ay) const {
    lv.laminar(s, mj, ax, ay);
  }
};

template <class Kernel, class Viscosity, class MemorySpace>
struct FluidForces {
  using RealView = Kokkos::View<Real*, MemorySpace>;
  using ConstRealView = Kokkos::View<const Real*, MemorySpace>;
  using ConstIntView = Kokkos::View<const int*, MemorySpace>;

  Kernel kernel;
  Viscosity viscosity;
  CellListView<MemorySpace> cells;
  MaterialTable<MemorySpace> materials;
  RealView x, y;
  ConstRealView vx, vy, rho, p, mass;
  ConstIntView material, kind;
  RealView ax, ay;
  Real gravity_x, gravity_y;
  bool include_solids;  // false with repulsive walls: solids act only through wall forces

  // Sums the candidate runs, one accumulator pair per vector lane (pair_loop.hpp); the state is
  // in the list's cell order.
  struct Sum {
    const FluidForces& f;
    int i, n;
    Real xi, yi, cutoff2, vxi, vyi, rho_i, p_term_i, c_i, mu_i;
    Real shift_x = 0, shift_y = 0;
    Real lane_ax[simd_lanes] = {}, lane_ay[simd_lanes] = {};

    KOKKOS_FORCEINLINE_FUNCTION void operator()(const int begin, const int end, const Real sx,
                                                const Real sy) {
      shift_x = sx;
      shift_y = sy;
      for_each_lane(begin, end, n, *this);
    }
    KOKKOS_FORCEINLINE_FUNCTION void term(const int j, const int lane, const bool valid) {
      const Real rx = xi - (f.x(j) + shift_x);
      const Real ry = yi - (f.y(j) + shift_y);
      const Real r2 = rx * rx + ry * ry;
      // & and |, not && and ||: no branches, so the block vectorises.
      const bool counts =
          valid & (r2 < cutoff2) & (j != i) &
          (f.include_solids | (f.kind(j) == static_cast<int>(ParticleKind::fluid)));
      const Real gf = f.kernel.gradient_factor_sq(r2);
      const MaterialParams& mat_j = f.materials(f.material(j));
      const PairState s{j,       rx,      ry,    r2,       vxi - f.vx(j),     vyi - f.vy(j),
                        rx * gf, ry * gf, rho_i, f.rho(j), c_i,               mat_j.sound_speed,
                        mu_i,    mat_j.viscosity};
      const Real mj = f.mass(j);
      const Real pij = p_term_i + f.p(j) / (s.rho_j * s.rho_j) + f.viscosity.artificial(s);
      Real pair_ax = -mj * pij * s.gx, pair_ay = -mj * pij * s.gy;
      f.viscosity.laminar(s, mj, pair_ax, pair_ay);
      lane_ax[lane] += counts ? pair_ax : Real(0);
      lane_ay[lane] += counts ? pair_ay : Real(0);
    }
  };

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    if (kind(i) != static_cast<int>(ParticleKind::fluid)) {
      ax(i) = 0;
      ay(i) = 0;
      return;
    }
    const Real rho_i = rho(i);
    const MaterialParams& mat_i = materials(material(i));
    const Real support = kernel.support();
    Sum sum{*this, i, static_cast<int>(x.extent(0)), x(i), y(i), support * support, vx(i), vy(i),
            rho_i, p(i) / (rho_i * rho_i), mat_i.sound_speed, mat_i.viscosity};
    for_each_candidate_range(cells, x(i), y(i), support, sum);
    ax(i) = sum_lanes(sum.lane_ax) + gravity_x;
    ay(i) = sum_lanes(sum.lane_ay) + gravity_y;
  }
};

}  // namespace capsph
