#pragma once
// Wendland C2 (2D): W = 7/(4 pi h^2) (1 - q/2)^4 (2q + 1), support 2h.
#include "core/kokkos_compat.hpp"
#include "core/types.hpp"
#include "smoothing/radial_kernel.hpp"

namespace capsph {

struct WendlandC2Kernel : FromRadius<WendlandC2Kernel> {
  static constexpr const char* name = "wendland_c2";
  static constexpr Real support_factor = 2;

  WendlandC2Kernel() = default;
  explicit WendlandC2Kernel(Real smoothing_length) : FromRadius(smoothing_length, 7, 4) {}

  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S value(const S r) const {
    const S q = r * S(inv_h);
    if (q >= 2) return 0;
    const S t = 1 - S(0.5) * q;
    const S t2 = t * t;
    return S(norm) * t2 * t2 * (2 * q + 1);
  }
  // dW/dq = -5 q norm (1 - q/2)^3, so (1/r) dW/dr = -5 norm (1 - q/2)^3 / h^2.
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S gradient_factor(const S r) const {
    const S q = r * S(inv_h);
    if (q >= 2) return 0;
    const S t = 1 - S(0.5) * q;
    return S(-5 * norm * inv_h * inv_h) * t * t * t;
  }
};

}  // namespace capsph
