#pragma once
// The SPH momentum equation's pair sums (docs/method.md §1), as a pair term of the traversals
// in neighbours/pair_traversal.hpp: the symmetric pressure gradient (Monaghan 1992) with the
// Monaghan artificial viscosity and the Morris (1997) laminar viscosity,
//
//   dv_i/dt = -sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij
//             + sum_j m_j (mu_i + mu_j) (r_ij . grad_i W_ij) v_ij / (rho_i rho_j (r^2 + 0.01 h^2)).
//
// The viscosity is a compile-time policy (viscosity_policies.hpp), so a sum without one has no
// branch for it. The same term sums a fluid's fluid partners (each pair once, given to both: the
// pressure and viscous terms are antisymmetric, so momentum is conserved to the rounding of the
// products) and its solid partners (a wall policy: the wall's extrapolated or summed pressure,
// its prescribed velocity). It adds to (ax, ay), which the momentum stage first sets to gravity.
#include "forces/acceleration_sink.hpp"
#include "forces/partner_data.hpp"
#include "forces/viscosity_policies.hpp"
#include "neighbours/pair_traversal.hpp"

namespace capsph {

// S: the arithmetic of the pair sums (double, or float in mixed and float precision).
template <class Kernel, class Viscosity, class MemorySpace, class PairArithmetic = Real>
struct MomentumPairs : AccelerationSink<MemorySpace, PairArithmetic> {
  using S = PairArithmetic;
  static constexpr int width = 2;
  static constexpr bool zero_beyond_cutoff = true;  // grad W is
  using RealView = Kokkos::View<Real*, MemorySpace>;
  using ConstRealView = Kokkos::View<const Real*, MemorySpace>;

  Kernel kernel;
  Viscosity viscosity;
  PartnerData<MemorySpace> partners;  // sound speed, viscosity
  RealView x, y;
  ConstRealView vx, vy, rho, p_over_rho2, mass;  // p_over_rho2: PressureTerm, P / rho^2

  KOKKOS_INLINE_FUNCTION Real cutoff() const { return kernel.support(); }

  struct Own {
    Real xi, yi, vxi, vyi;
    S rho_i, p_term_i, c_i, mu_i, m_i;  // p_term_i = P_i / rho_i^2
  };
  KOKKOS_INLINE_FUNCTION Own own(const int i) const {
    return {x(i),
            y(i),
            vx(i),
            vy(i),
            S(rho(i)),
            S(p_over_rho2(i)),
            S(partners.sound_speed(i)),
            S(partners.viscosity(i)),
            S(mass(i))};
  }

  KOKKOS_FORCEINLINE_FUNCTION void pair(const Own& o, const PairIndex j, const Separation<S>& d,
                                        S (&to_i)[2], S (&to_j)[2]) const {
    const S gf = kernel.gradient_factor_sq(d.r2);
    const PairState<S> s{j,
                         d.rx,
                         d.ry,
                         d.r2,
                         S(o.vxi - vx(j)),
                         S(o.vyi - vy(j)),
                         d.rx * gf,
                         d.ry * gf,
                         o.rho_i,
                         S(rho(j)),
                         o.c_i,
                         S(partners.sound_speed(j)),
                         o.mu_i,
                         S(partners.viscosity(j))};
    const S mj = S(mass(j));
    // grad_j W_ji = -grad_i W_ij: i takes -m_j of P_ij grad_i W_ij and j takes +m_i of it.
    const S pij = o.p_term_i + S(p_over_rho2(j)) + viscosity.artificial(s);
    const S px = pij * s.gx, py = pij * s.gy;
    to_i[0] = -mj * px;
    to_i[1] = -mj * py;
    to_j[0] = o.m_i * px;
    to_j[1] = o.m_i * py;
    viscosity.laminar(s, o.m_i, mj, to_i, to_j);
  }
};

// P / rho^2 of every particle, once per evaluation: each pair then reads it instead of dividing.
template <class MemorySpace>
struct PressureTerm {
  Kokkos::View<const Real*, MemorySpace> p, rho;
  Kokkos::View<Real*, MemorySpace> p_over_rho2;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    p_over_rho2(i) = p(i) / (rho(i) * rho(i));
  }
};

// (ax, ay) = gravity on fluid particles, zero on solids: what the momentum sums add to.
template <class MemorySpace>
struct BodyForce {
  Kokkos::View<Real*, MemorySpace> ax, ay;
  Kokkos::View<const int*, MemorySpace> kind;
  Real gx, gy;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const bool fluid = kind(i) == static_cast<int>(ParticleKind::fluid);
    ax(i) = fluid ? gx : Real(0);
    ay(i) = fluid ? gy : Real(0);
  }
};

}  // namespace capsph
