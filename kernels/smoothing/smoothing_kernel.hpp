#pragma once
// Run-time choice of the smoothing kernel, mapped once onto the compile-time kernel types.
//
// Physics kernels are templates over the kernel struct (one of the few compile-time axes);
// with_smoothing_kernel() is the single place a scene's choice picks the instantiation.
#include "smoothing/cubic_spline.hpp"
#include "smoothing/gaussian.hpp"
#include "smoothing/smoothing_kernel_kind.hpp"
#include "smoothing/wendland_c2.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace capsph {

inline SmoothingKernelKind parse_smoothing_kernel(const std::string& name) {
  if (name == GaussianKernel::name) return SmoothingKernelKind::gaussian;
  if (name == CubicSplineKernel::name) return SmoothingKernelKind::cubic_spline;
  if (name == WendlandC2Kernel::name) return SmoothingKernelKind::wendland_c2;
  throw std::invalid_argument("unknown smoothing kernel '" + name +
                              "' (expected gaussian, cubic_spline or wendland_c2)");
}

inline const char* smoothing_kernel_name(SmoothingKernelKind kind) {
  switch (kind) {
    case SmoothingKernelKind::gaussian:
      return GaussianKernel::name;
    case SmoothingKernelKind::cubic_spline:
      return CubicSplineKernel::name;
    case SmoothingKernelKind::wendland_c2:
      return WendlandC2Kernel::name;
  }
  return "?";
}

// Support radius (in units of h) of a kernel kind.
inline Real smoothing_support_factor(SmoothingKernelKind kind) {
  switch (kind) {
    case SmoothingKernelKind::gaussian:
      return GaussianKernel::support_factor;
    case SmoothingKernelKind::cubic_spline:
      return CubicSplineKernel::support_factor;
    case SmoothingKernelKind::wendland_c2:
      return WendlandC2Kernel::support_factor;
  }
  return 0;
}

// Calls f(kernel) with the kernel struct of the given kind and smoothing length h.
template <class F>
decltype(auto) with_smoothing_kernel(SmoothingKernelKind kind, Real h, F&& f) {
  switch (kind) {
    case SmoothingKernelKind::cubic_spline:
      return f(CubicSplineKernel(h));
    case SmoothingKernelKind::wendland_c2:
      return f(WendlandC2Kernel(h));
    case SmoothingKernelKind::gaussian:
      break;
  }
  return f(GaussianKernel(h));
}

// L0^2 sum_j W(|r_j|) over an infinite square lattice of spacing L0 (the particle at the origin
// included): the summation density of a lattice at rest, in units of rho0.
template <class Kernel>
Real lattice_kernel_sum(const Kernel& kernel, Real spacing) {
  const int reach = static_cast<int>(kernel.support() / spacing) + 1;
  Real sum = 0;
  for (int j = -reach; j <= reach; ++j)
    for (int i = -reach; i <= reach; ++i)
      sum += kernel.value(spacing * std::sqrt(Real(i * i + j * j)));
  return sum * spacing * spacing;
}

}  // namespace capsph
