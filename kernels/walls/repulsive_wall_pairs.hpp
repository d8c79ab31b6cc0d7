#pragma once
// The Monaghan & Kajtar (2009) boundary force on a fluid particle a from each solid particle k
// (docs/method.md §4; docs/walls.md): with the repulsive wall model the only force that keeps
// fluid out of the solids, with the others a guard against penetration at contact lines,
//   f = (K/beta) (r / |r|^2) Phi(q) 2 m_k/(m_a + m_k),   q = |r|/h < 2,
//   Phi(q) = (1.77/32)(1 + 5q/2 + 2q^2)(2 - q)^5.
// A pair term of neighbours/pair_traversal.hpp, gathered by fluid particles over the solids.
#include "core/one_if.hpp"
#include "forces/acceleration_sink.hpp"
#include "neighbours/pair_traversal.hpp"

namespace capsph {

template <class MemorySpace, class PairArithmetic = Real>
struct RepulsiveWallPairs : AccelerationSink<MemorySpace, PairArithmetic> {
  using S = PairArithmetic;
  static constexpr int width = 2;
  static constexpr bool zero_beyond_cutoff = true;  // (2 - q)^5 vanishes at q = 2
  using RealView = Kokkos::View<Real*, MemorySpace>;

  Real k_over_beta, h;
  RealView x, y, mass;

  KOKKOS_INLINE_FUNCTION Real cutoff() const { return 2 * h; }

  struct Own {
    Real xi, yi;
    S m_i;
  };
  KOKKOS_INLINE_FUNCTION Own own(const int i) const { return {x(i), y(i), S(mass(i))}; }

  KOKKOS_FORCEINLINE_FUNCTION void pair(const Own& o, const PairIndex j, const Separation<S>& d,
                                        S (&to_i)[2], S (&to_j)[2]) const {
    const S q = math::sqrt(d.r2) / S(h);
    const S t = 2 - q, t2 = t * t;
    const S phi = S(1.77 / 32) * (1 + S(2.5) * q + 2 * q * q) * t2 * t2 * t;
    const S mj = S(mass(j));
    // r = 0 (a fluid particle on a solid's spot) kept finite: no direction, rx = ry = 0.
    const S f = S(k_over_beta) * phi * 2 * mj / ((o.m_i + mj) * (d.r2 + one_if<S>(d.r2 == 0)));
    to_i[0] = f * d.rx;
    to_i[1] = f * d.ry;
    to_j[0] = to_j[1] = 0;  // solids feel nothing
  }
};

}  // namespace capsph
