#pragma once
// The pair loops evaluate a kernel from r^2 (value_sq, gradient_factor_sq): the Gaussian needs no
// square root, the polynomial kernels are functions of r. A polynomial kernel derives from
// FromRadius<Kernel> to get the r^2 forms of its value(r) and gradient_factor(r), and its
// smoothing length, 1/h and normalisation.
#include "core/kokkos_compat.hpp"
#include "core/types.hpp"

#include <type_traits>

namespace capsph {

template <class Kernel>
struct FromRadius {
  Real h = 1, inv_h = 1, norm = 1;

  FromRadius() = default;
  // W = norm f(r/h) with norm = numerator / (denominator pi h^2), the 2D normalisation as the
  // kernel's formula writes it (so norm rounds as that formula does).
  FromRadius(Real smoothing_length, Real numerator, Real denominator)
      : h(smoothing_length),
        inv_h(1 / smoothing_length),
        norm(numerator /
             (denominator * Real(3.14159265358979323846) * smoothing_length * smoothing_length)) {}

  KOKKOS_INLINE_FUNCTION Real support() const { return Kernel::support_factor * h; }

  // S is the pair loop's arithmetic (double, or float in mixed precision).
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S value_sq(const S r2) const {
    static_assert(std::is_floating_point_v<S>, "a kernel evaluates in float or double");
    return static_cast<const Kernel&>(*this).value(math::sqrt(r2));
  }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S gradient_factor_sq(const S r2) const {
    static_assert(std::is_floating_point_v<S>, "a kernel evaluates in float or double");
    return static_cast<const Kernel&>(*this).gradient_factor(math::sqrt(r2));
  }
};

}  // namespace capsph
