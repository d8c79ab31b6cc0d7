#pragma once
// The method's interfacial viscous force (docs/method.md section 5; docs/walls.md): on a liquid
// particle l from each solid particle s with r_ls <= L0^S, F_l = -2 eta* (v_l - v_s), with the
// solid's prescribed velocity. A pair term of neighbours/pair_traversal.hpp, gathered by fluid
// particles over the solids; the smooth form is smooth_interfacial_viscosity.hpp.
#include "core/one_if.hpp"
#include "forces/acceleration_sink.hpp"
#include "neighbours/pair_traversal.hpp"

namespace capsph {

template <class MemorySpace, class PairArithmetic = Real>
struct InterfacialDragPairs : AccelerationSink<MemorySpace, PairArithmetic> {
  using S = PairArithmetic;
  static constexpr int width = 2;
  static constexpr bool zero_beyond_cutoff = true;
  using RealView = Kokkos::View<Real*, MemorySpace>;

  Real eta, cut;  // eta* (Pa s), L0^S (m)
  RealView x, y, vx, vy, mass;

  // A hair beyond L0^S, so that the traversal's strict r < cutoff keeps the pairs at exactly
  // r = L0^S, which a lattice has and the method's r <= L0^S counts.
  KOKKOS_INLINE_FUNCTION Real cutoff() const { return cut * (1 + 1e-12); }

  struct Own {
    Real xi, yi, vxi, vyi;
    S factor;  // -2 eta* / m_l
  };
  KOKKOS_INLINE_FUNCTION Own own(const int i) const {
    return {x(i), y(i), vx(i), vy(i), S(-2 * eta / mass(i))};
  }

  KOKKOS_FORCEINLINE_FUNCTION void pair(const Own& o, const PairIndex j, const Separation<S>& d,
                                        S (&to_i)[2], S (&to_j)[2]) const {
    const S f = o.factor * one_if<S>(d.r2 <= S(cut * cut));
    to_i[0] = f * S(o.vxi - vx(j));
    to_i[1] = f * S(o.vyi - vy(j));
    to_j[0] = to_j[1] = 0;  // solids feel nothing
  }
};

}  // namespace capsph
