#pragma once
// Algebraic least-squares circle fit (Kasa): minimises sum (x^2 + y^2 + D x + E y + F)^2 over
// the points, a small linear problem solved with Eigen on the host (docs/method.md section 7).
#include "core/types.hpp"

#include <vector>

namespace capsph {

struct Circle {
  Real cx = 0, cy = 0, radius = 0;
  Real rms_residual = 0;  // root mean square of |p - c| - radius over the points (m)
  bool valid = false;     // false for fewer than 3 points or collinear points
};

Circle fit_circle(const std::vector<Real>& x, const std::vector<Real>& y);

}  // namespace capsph
