#pragma once
// Least-squares straight line y = a + b x with the standard errors of a and b (from the residual
// variance and (X^T X)^-1) and R^2, the building block of the trend, speed and power-law fits
// (analysis/drop_analysis.hpp has a lighter fit_line without the intercept error and R^2).
#include <vector>

namespace capsph {

struct LeastSquaresLine {
  bool valid = false;  // at least 2 points with distinct x
  double intercept = 0, slope = 0;
  double intercept_error = 0, slope_error = 0;  // standard errors; 0 with only 2 points
  double r_squared = 0;                         // 1 - RSS/TSS (1 when y is constant and fitted)
  std::size_t points = 0;
};

LeastSquaresLine fit_least_squares_line(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace capsph
