#include "study/least_squares_line.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace capsph {

LeastSquaresLine fit_least_squares_line(const std::vector<double>& x,
                                        const std::vector<double>& y) {
  LeastSquaresLine fit;
  const std::size_t n = x.size() < y.size() ? x.size() : y.size();
  fit.points = n;
  if (n < 2) return fit;
  // Centre x first: (X^T X) of raw times such as 0.01 .. 0.05 s is badly conditioned, the
  // centred one is diagonal. The intercept is moved back to x = 0 afterwards.
  double mean_x = 0;
  for (std::size_t i = 0; i < n; ++i) mean_x += x[i];
  mean_x /= static_cast<double>(n);
  Eigen::MatrixXd X(static_cast<Eigen::Index>(n), 2);
  Eigen::VectorXd Y(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    X(r, 0) = 1;
    X(r, 1) = x[i] - mean_x;
    Y(r) = y[i];
  }
  const Eigen::Matrix2d xtx = X.transpose() * X;
  if (!(xtx(1, 1) > 0)) return fit;  // every x equal: no slope
  const Eigen::Matrix2d inverse = xtx.inverse();
  const Eigen::Vector2d beta = inverse * (X.transpose() * Y);
  const Eigen::VectorXd residual = Y - X * beta;
  const double rss = residual.squaredNorm();
  const double tss = (Y.array() - Y.mean()).matrix().squaredNorm();
  // Unbiased residual variance: n - 2 degrees of freedom.
  const double variance = n > 2 ? rss / static_cast<double>(n - 2) : 0;
  // Covariance of (intercept at mean_x, slope) is variance (X^T X)^-1; moving the intercept to
  // x = 0 (a = a_c - b mean_x) adds the slope's share.
  const double var_c = variance * inverse(0, 0), var_b = variance * inverse(1, 1);
  fit.valid = true;
  fit.slope = beta(1);
  fit.intercept = beta(0) - beta(1) * mean_x;
  fit.slope_error = std::sqrt(var_b);
  fit.intercept_error =
      std::sqrt(var_c + mean_x * mean_x * var_b - 2 * mean_x * variance * inverse(0, 1));
  fit.r_squared = tss > 0 ? 1 - rss / tss : 1;
  return fit;
}

}  // namespace capsph
