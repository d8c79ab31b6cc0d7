#pragma once
// The dynamic-contact-angle law of the study (docs/method.md section 6):
//   |cos theta_s - cos theta_d| = A Ca^B,
// fitted as the straight line log y = log A + B log x by least squares. The standard errors come
// from the residual variance and (X^T X)^-1 (least_squares_line.hpp); the error of A is propagated
// to first order from that of log A (A_err = A se(log A)), exact for small relative errors.
#include <string>
#include <vector>

namespace capsph {

struct PowerLawFit {
  bool fitted = false;  // false: fewer than minimum_points usable points
  double A = 0, A_error = 0;
  double B = 0, B_error = 0;
  double log_A_error = 0;  // standard error of log A
  double r_squared = 0;    // of the log-log line
  std::size_t points = 0;  // points with x > 0 and y > 0 (finite) that entered the fit
  std::string note;        // why there is no fit
};

// Three points is the least that leaves a residual to estimate the errors from.
inline constexpr std::size_t power_law_minimum_points = 3;

// Fits y = A x^B over the pairs with finite x > 0 and y > 0 (others are skipped).
PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace capsph
