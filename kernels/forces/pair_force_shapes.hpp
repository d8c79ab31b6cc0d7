#pragma once
// Shapes of the pairwise inter-particle force F(r)/s (docs/method.md section 3); F > 0 repels.
// Each is a small struct with range() and value(r), chosen at compile time.
#include "core/kokkos_compat.hpp"
#include "core/one_if.hpp"
#include "core/types.hpp"

namespace capsph {

// Tartakovsky & Meakin (2005): F = s cos(3 pi r / (2 h_p)) for r <= h_p: repulsive below
// h_p/3, attractive beyond.
struct CosinePairForce {
  Real h_p = 1, k = 1;
  CosinePairForce() = default;
  explicit CosinePairForce(Real range)
      : h_p(range), k(3 * Real(3.14159265358979323846) / (2 * range)) {}
  KOKKOS_INLINE_FUNCTION Real range() const { return h_p; }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S value(const S r) const {
    return r <= S(h_p) ? S(math::cos(S(k) * r)) : S(0);
  }
};

// Kordilla et al. (2013) / Tartakovsky & Panchenko (2016) family:
// F = s [A psi(r, h1) - B psi(r, h2)], h1 = ratio h2, with the unnormalised cubic spline
// psi(q) = 1 - 6q^2 + 6q^3 (q < 1/2), 2 (1 - q)^3 (1/2 <= q < 1).
struct SplinePairForce {
  Real h2 = 1, h1 = 1, a = 2, b = 1;
  Real inv_h1 = 1, inv_h2 = 1;  // multiplied, not divided: a division is four multiplies' time
  SplinePairForce() = default;
  SplinePairForce(Real range, Real ratio, Real repulsion, Real attraction)
      : h2(range),
        h1(ratio * range),
        a(repulsion),
        b(attraction),
        inv_h1(1 / (ratio * range)),
        inv_h2(1 / range) {}
  // Both pieces computed and masked, not branched: the capillary pair loop vectorises.
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION static S psi(const S q) {
    const S inner = 1 - 6 * q * q + 6 * q * q * q;
    const S t = 1 - q;
    const S outer = 2 * t * t * t;
    return inner * one_if<S>(q < S(0.5)) + outer * one_if<S>((q >= S(0.5)) & (q < 1));
  }
  KOKKOS_INLINE_FUNCTION Real range() const { return h2; }
  // S: the pair loop's arithmetic (double, or float in mixed precision).
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S value(const S r) const {
    return S(a) * psi(r * S(inv_h1)) - S(b) * psi(r * S(inv_h2));
  }
};

}  // namespace capsph
