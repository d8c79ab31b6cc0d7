#pragma once
// The pairwise inter-particle force (docs/method.md section 3): F_ij = s_ab F(r) e_ij on i from j,
// F > 0 repelling, between fluid-fluid and fluid-solid pairs alike (its liquid-liquid strength
// sets the surface tension, the liquid-solid one the contact angle; solids feel nothing). A pair
// term of neighbours/pair_traversal.hpp: i takes F/m_i along e_ij, j takes -F/m_j. The shape is a
// compile-time policy (pair_force_shapes.hpp), zero at and beyond its range.
#include "forces/acceleration_sink.hpp"
#include "forces/pair_force_shapes.hpp"
#include "forces/partner_data.hpp"
#include "neighbours/pair_traversal.hpp"

namespace capsph {

// S: the arithmetic of the pair sums (double, or float in mixed and float precision).
template <class Shape, class MemorySpace, class PairArithmetic = Real>
struct CohesionPairs : AccelerationSink<MemorySpace, PairArithmetic> {
  using S = PairArithmetic;
  using Index = LaneIndex<S>;  // no 32-bit data in the double loop: one AVX-512 vector
  static constexpr int width = 2;
  static constexpr bool zero_beyond_cutoff = true;  // the shape is
  using RealView = Kokkos::View<Real*, MemorySpace>;

  Shape shape;
  Kokkos::View<const Real*, MemorySpace> strength;  // num_materials^2
  int num_materials;
  PartnerData<MemorySpace> partners;  // the material id and 1/m as Reals (partner_data.hpp)
  RealView x, y;

  KOKKOS_INLINE_FUNCTION Real cutoff() const { return shape.range(); }

  struct Own {
    Real xi, yi;
    S inv_m_i;
    Index row;  // mat_i * num_materials: i's row of the strength table
  };
  KOKKOS_INLINE_FUNCTION Own own(const int i) const {
    return {x(i), y(i), S(partners.inverse_mass(i)),
            static_cast<Index>(partners.material(i)) * static_cast<Index>(num_materials)};
  }

  KOKKOS_FORCEINLINE_FUNCTION void pair(const Own& o, const PairIndex j, const Separation<S>& d,
                                        S (&to_i)[2], S (&to_j)[2]) const {
    const S r = math::sqrt(d.r2);
    // F / r, with r = 0 (two particles on one spot: no direction, and rx = ry = 0) kept finite.
    const S f_r = S(strength(o.row + static_cast<Index>(partners.material(j)))) * shape.value(r) /
                  (r + one_if<S>(r == 0));
    const S fi = f_r * o.inv_m_i, fj = f_r * S(partners.inverse_mass(j));
    to_i[0] = fi * d.rx;
    to_i[1] = fi * d.ry;
    to_j[0] = -fj * d.rx;
    to_j[1] = -fj * d.ry;
  }
};

}  // namespace capsph
