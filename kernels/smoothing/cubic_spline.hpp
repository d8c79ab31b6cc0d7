#pragma once
// Cubic spline M4 (2D, Monaghan & Lattanzio): support 2h,
// W = 10/(7 pi h^2) {1 - 1.5q^2 + 0.75q^3 (q < 1); 0.25 (2 - q)^3 (1 <= q < 2)}.
#include "core/kokkos_compat.hpp"
#include "core/types.hpp"
#include "smoothing/radial_kernel.hpp"

namespace capsph {

struct CubicSplineKernel : FromRadius<CubicSplineKernel> {
  static constexpr const char* name = "cubic_spline";
  static constexpr Real support_factor = 2;

  CubicSplineKernel() = default;
  explicit CubicSplineKernel(Real smoothing_length) : FromRadius(smoothing_length, 10, 7) {}

  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S value(const S r) const {
    const S q = r * S(inv_h);
    if (q < 1) return S(norm) * (1 - S(1.5) * q * q + S(0.75) * q * q * q);
    if (q < 2) {
      const S t = 2 - q;
      return S(norm) * S(0.25) * t * t * t;
    }
    return 0;
  }
  // (1/r) dW/dr: dW/dq = norm (-3q + 2.25q^2) for q < 1 and -0.75 norm (2 - q)^2 for q < 2.
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S gradient_factor(const S r) const {
    const S q = r * S(inv_h);
    const S norm_h2 = S(norm * (inv_h * inv_h));
    if (q < 1) return norm_h2 * (-3 + S(2.25) * q);
    if (q < 2) {
      const S t = 2 - q;
      // (-0.75 norm) first: the order of the double-only version before float support.
      return -S(0.75) * S(norm) * S(inv_h * inv_h) * t * t / q;
    }
    return 0;
  }
};

}  // namespace capsph
