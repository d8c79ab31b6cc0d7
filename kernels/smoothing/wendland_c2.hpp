#pragma once
// Wendland C2 (2D): W = 7/(4 pi h^2) (1 - q/2)^4 (2q + 1), support 2h.
#include "core/kokkos_compat.hpp"
#include "core/types.hpp"
#include "smoothing/radial_kernel.hpp"

#include <type_traits>

namespace capsph {

struct WendlandC2Kernel : FromRadius<WendlandC2Kernel> {
  static constexpr const char* name = "wendland_c2";
  static constexpr Real support_factor = 2;

  Real h = 1, inv_h = 1, norm = 1;

  WendlandC2Kernel() = default;
  explicit WendlandC2Kernel(Real smoothing_length)
      : h(smoothing_length),
        inv_h(1 / smoothing_length),
        norm(7 / (4 * Real(3.14159265358979323846) * smoothing_length * smoothing_length)) {}

  KOKKOS_INLINE_FUNCTION Real support() const { return support_factor * h; }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S value(const S r) const {
    static_assert(std::is_floating_point_v<S>, "a kernel evaluates in float or double");
    const S q = r * S(inv_h);
    if (q >= 2) return 0;
    const S t = 1 - S(0.5) * q;
    const S t2 = t * t;
    return S(norm) * t2 * t2 * (2 * q + 1);
  }
  // dW/dq = -5 q norm (1 - q/2)^3, so (1/r) dW/dr = -5 norm (1 - q/2)^3 / h^2.
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S gradient_factor(const S r) const {
    static_assert(std::is_floating_point_v<S>, "a kernel evaluates in float or double");
    const S q = r * S(inv_h);
    if (q >= 2) return 0;
    const S t = 1 - S(0.5) * q;
    return S(-5 * norm * inv_h * inv_h) * t * t * t;
  }
};

}  // namespace capsph
