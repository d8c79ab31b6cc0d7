#pragma once
// Summation density, rho_i = sum_j m_j W(r_ij, h) (physics.md section 1), as a pair term of the
// traversals in neighbours/pair_traversal.hpp: the pair m_j W to i and m_i W to j. It adds to
// rho, which the density stage first sets to the self term m_i W(0) (solver/force_stages.hpp);
// which neighbours contribute is the choice of traversals (fluid only, or solids too).
#include "neighbours/pair_traversal.hpp"

namespace capsph {

// S: the arithmetic of the pair sums (double, or float in mixed and float precision).
template <class Kernel, class MemorySpace, class PairArithmetic = Real>
struct DensityPairs {
  using S = PairArithmetic;
  static constexpr int width = 1;
  static constexpr bool zero_beyond_cutoff = true;  // the kernel is
  using RealView = Kokkos::View<Real*, MemorySpace>;

  Kernel kernel;
  RealView x, y, mass, rho;

  KOKKOS_INLINE_FUNCTION Real cutoff() const { return kernel.support(); }

  struct Own {
    Real xi, yi;
    S m_i;
  };
  KOKKOS_INLINE_FUNCTION Own own(const int i) const { return {x(i), y(i), S(mass(i))}; }

  // Kernels are zero at and beyond their support: no range test of their own.
  KOKKOS_FORCEINLINE_FUNCTION void pair(const Own& o, const PairIndex j, const Separation<S>& d,
                                        S (&to_i)[1], S (&to_j)[1]) const {
    const S w = kernel.value_sq(d.r2);
    to_i[0] = S(mass(j)) * w;
    to_j[0] = o.m_i * w;
  }
  KOKKOS_INLINE_FUNCTION void gathered(const int i, const Own&, const Real (&sum)[1]) const {
    rho(i) += sum[0];
  }
  KOKKOS_FORCEINLINE_FUNCTION void given(const PairIndex j, const S (&share)[1],
                                         const bool inside) const {
    Real& rho_j = rho(j);  // the address unconditionally: a masked store (pair_loop.hpp)
    if (inside) rho_j += Real(share[0]);
  }
  KOKKOS_INLINE_FUNCTION void swept(const int i, const Real (&sum)[1]) const { rho(i) += sum[0]; }
};

// rho_i = m_i W(0), the self term the pair sums add to.
template <class MemorySpace>
struct SelfDensity {
  Kokkos::View<Real*, MemorySpace> mass, rho;
  Real self_value;  // W(0), once: an exponential per particle is 1.7 % of a step
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const { rho(i) = mass(i) * self_value; }
};

}  // namespace capsph
