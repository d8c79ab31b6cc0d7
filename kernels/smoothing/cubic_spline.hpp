#pragma once
// Cubic spline M4 (2D, Monaghan & Lattanzio): support 2h,
// W = 10/(7 pi h^2) {1 - 1.5q^2 + 0.75q^3 (q < 1); 0.25 (2 - q)^3 (1 <= q < 2)}.
#include "core/kokkos_compat.hpp"
#include "core/types.hpp"
#include "smoothing/radial_kernel.hpp"

#include <type_traits>

namespace capsph {

struct CubicSplineKernel : FromRadius<CubicSplineKernel> {
  static constexpr const char* name = "cubic_spline";
  static constexpr Real support_factor = 2;

  Real h = 1, inv_h = 1, norm = 1;

  CubicSplineKernel() = default;
  explicit CubicSplineKernel(Real smoothing_length)
      : h(smoothing_length),
        inv_h(1 / smoothing_length),
        norm(10 / (7 * Real(3.14159265358979323846) * smoothing_length * smoothing_length)) {}

  KOKKOS_INLINE_FUNCTION Real support() const { return support_factor * h; }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S value(const S r) const {
    static_assert(std::is_floating_point_v<S>, "a kernel evaluates in float or double");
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
    static_assert(std::is_floating_point_v<S>, "a kernel evaluates in float or double");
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
