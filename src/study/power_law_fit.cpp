#include "study/power_law_fit.hpp"

#include "study/least_squares_line.hpp"

#include <cmath>

namespace capsph {

PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i]) && x[i] > 0 && y[i] > 0) {
      lx.push_back(std::log(x[i]));
      ly.push_back(std::log(y[i]));
    }
  PowerLawFit fit;
  fit.points = lx.size();
  if (lx.size() < power_law_minimum_points) {
    fit.note = "not enough points (" + std::to_string(lx.size()) + ", need " +
               std::to_string(power_law_minimum_points) + ")";
    return fit;
  }
  const LeastSquaresLine line = fit_least_squares_line(lx, ly);
  if (!line.valid) {
    fit.note = "not enough points (every Ca equal)";
    return fit;
  }
  fit.fitted = true;
  fit.B = line.slope;
  fit.B_error = line.slope_error;
  fit.A = std::exp(line.intercept);
  fit.log_A_error = line.intercept_error;
  fit.A_error = fit.A * line.intercept_error;
  fit.r_squared = line.r_squared;
  return fit;
}

}  // namespace capsph
