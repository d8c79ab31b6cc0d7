#pragma once
// The pair loops evaluate a kernel from r^2 (value_sq, gradient_factor_sq): the Gaussian needs no
// square root, the polynomial kernels are functions of r. A polynomial kernel derives from
// FromRadius<Kernel> to get the r^2 forms of its value(r) and gradient_factor(r).
#include "core/kokkos_compat.hpp"

namespace capsph {

template <class Kernel>
struct FromRadius {
  // S is the pair loop's arithmetic (double, or float in mixed precision).
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S value_sq(const S r2) const {
    return static_cast<const Kernel&>(*this).value(math::sqrt(r2));
  }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S gradient_factor_sq(const S r2) const {
    return static_cast<const Kernel&>(*this).gradient_factor(math::sqrt(r2));
  }
};

}  // namespace capsph
