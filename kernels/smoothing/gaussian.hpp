#pragma once
// Gaussian kernel (2D), the paper's choice: W = exp(-q^2)/(pi h^2), q = r/h, truncated at 3h.
// Truncation loses a mass fraction e^-9 ~ 1.2e-4 (not renormalised, as in the paper).
#include "core/kokkos_compat.hpp"
#include "core/types.hpp"

#include <type_traits>
#include "smoothing/exp_nonpositive.hpp"

namespace capsph {

struct GaussianKernel {
  static constexpr const char* name = "gaussian";
  static constexpr Real support_factor = 3;  // support = 3h

  Real h = 1, inv_h2 = 1, norm = 1;

  GaussianKernel() = default;
  explicit GaussianKernel(Real smoothing_length)
      : h(smoothing_length),
        inv_h2(1 / (smoothing_length * smoothing_length)),
        norm(1 / (Real(3.14159265358979323846) * smoothing_length * smoothing_length)) {}

  KOKKOS_INLINE_FUNCTION Real support() const { return support_factor * h; }

  // W from r^2: the pair loops have r^2 and the Gaussian needs no square root. Zero at and
  // beyond the support. S is the pair loop's arithmetic (double, or float in mixed precision).
  // Multiplied by the inside test rather than selected: a select here stops the pair loops'
  // vectorisation (GCC 12 sinks the exp into a branch).
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S value_sq(const S r2) const {
    static_assert(std::is_floating_point_v<S>, "a kernel evaluates in float or double");
    const S q2 = r2 * S(inv_h2);
    return S(norm) * exp_nonpositive(-q2) * S(q2 < S(support_factor * support_factor));
  }
  // (1/r) dW/dr from r^2, so that grad_i W_ij = r_ij * gradient_factor_sq(r_ij^2); finite at 0.
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION S gradient_factor_sq(const S r2) const {
    static_assert(std::is_floating_point_v<S>, "a kernel evaluates in float or double");
    return S(-2 * inv_h2) * value_sq(r2);
  }
  KOKKOS_FORCEINLINE_FUNCTION Real value(const Real r) const { return value_sq(r * r); }
  KOKKOS_FORCEINLINE_FUNCTION Real gradient_factor(const Real r) const {
    return gradient_factor_sq(r * r);
  }
};

}  // namespace capsph
