#pragma once
// Least-squares straight line y = slope x + intercept, with the standard error of the slope
// and the root mean square residual: the Laplace fit of the drops, the calibrations' trends and
// their cos(theta) against the strength ratio. (study/least_squares_line.hpp adds the
// intercept's error and R^2 for the study's fits.)
#include "core/types.hpp"

#include <cstddef>
#include <vector>

namespace capsph {

struct LineFit {
  Real slope = 0, intercept = 0;
  Real slope_error = 0;
  Real rms_residual = 0;
  std::size_t points = 0;
  bool valid = false;  // at least 2 points with distinct x
};

LineFit fit_line(const std::vector<Real>& x, const std::vector<Real>& y);

}  // namespace capsph
