// The power-law fit of the study, |cos theta_s - cos theta_d| = A Ca^B (study/power_law_fit.hpp):
// exact data give A and B to round-off; noisy data (log-normal scatter of known sigma) give them
// within 4 of their true standard errors; the reported standard errors agree with the spread of
// A and B over many noisy repetitions (Monte Carlo).
#include "study/power_law_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using capsph::fit_power_law;
using capsph::PowerLawFit;

// Capillary numbers as in the study: log-spaced over three decades.
std::vector<double> capillary_numbers(int n) {
  std::vector<double> x;
  for (int i = 0; i < n; ++i) x.push_back(1e-5 * std::pow(1e3, i / double(n - 1)));
  return x;
}

// The exact standard errors of log A and B for scatter sigma in log y: the least-squares
// covariance sigma^2 (X^T X)^-1 with X = [1, log x].
void true_errors(const std::vector<double>& x, double sigma, double& se_log_a, double& se_b) {
  double mean = 0;
  for (double v : x) mean += std::log(v);
  mean /= x.size();
  double sxx = 0;
  for (double v : x) sxx += (std::log(v) - mean) * (std::log(v) - mean);
  se_b = sigma / std::sqrt(sxx);
  se_log_a = sigma * std::sqrt(1.0 / x.size() + mean * mean / sxx);
}

TEST(StudyPowerLaw, ExactDataGiveAAndBToRoundOff) {
  const double A = 0.83, B = 0.55;
  const std::vector<double> x = capillary_numbers(6);
  std::vector<double> y;
  for (double v : x) y.push_back(A * std::pow(v, B));
  const PowerLawFit f = fit_power_law(x, y);
  ASSERT_TRUE(f.fitted);
  EXPECT_NEAR(f.A, A, 1e-12 * A);
  EXPECT_NEAR(f.B, B, 1e-12);
  EXPECT_LT(f.B_error, 1e-12);
  EXPECT_LT(f.A_error, 1e-12);
  EXPECT_NEAR(f.r_squared, 1.0, 1e-12);
  EXPECT_EQ(f.points, 6u);
}

TEST(StudyPowerLaw, NoisyDataWithinFourStandardErrors) {
  // log y = log A + B log x + N(0, sigma): a 4-sigma bound fails for a given seed with
  // probability 6e-5 per parameter, so the test is stable for any seed.
  const double A = 0.4, B = 0.62, sigma = 0.1;
  const std::vector<double> x = capillary_numbers(12);
  std::mt19937_64 random(12345);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<double> y;
  for (double v : x) y.push_back(A * std::pow(v, B) * std::exp(noise(random)));
  double se_log_a = 0, se_b = 0;
  true_errors(x, sigma, se_log_a, se_b);
  const PowerLawFit f = fit_power_law(x, y);
  ASSERT_TRUE(f.fitted);
  EXPECT_LT(std::fabs(f.B - B), 4 * se_b);
  EXPECT_LT(std::fabs(std::log(f.A) - std::log(A)), 4 * se_log_a);
  EXPECT_NEAR(f.A_error, f.A * f.log_A_error, 1e-15);  // first-order propagation
}

TEST(StudyPowerLaw, StandardErrorsAgreeWithMonteCarlo) {
  // M repetitions: the empirical standard deviation of B over them has relative standard error
  // 1/sqrt(2(M-1)); the root mean square of the reported errors (each from the residual variance
  // with n-2 degrees of freedom) has 1/sqrt(2(n-2)M). Allowed: 4 of their combined error.
  const int M = 4000, n = 12;
  const double A = 0.4, B = 0.62, sigma = 0.1;
  const std::vector<double> x = capillary_numbers(n);
  std::mt19937_64 random(2024);
  std::normal_distribution<double> noise(0.0, sigma);
  double sum_b = 0, sum_b2 = 0, sum_la = 0, sum_la2 = 0, sum_se_b2 = 0, sum_se_la2 = 0;
  for (int m = 0; m < M; ++m) {
    std::vector<double> y;
    for (double v : x) y.push_back(A * std::pow(v, B) * std::exp(noise(random)));
    const PowerLawFit f = fit_power_law(x, y);
    ASSERT_TRUE(f.fitted);
    sum_b += f.B;
    sum_b2 += f.B * f.B;
    sum_la += std::log(f.A);
    sum_la2 += std::log(f.A) * std::log(f.A);
    sum_se_b2 += f.B_error * f.B_error;
    sum_se_la2 += f.log_A_error * f.log_A_error;
  }
  auto spread = [&](double s, double s2) { return std::sqrt((s2 - s * s / M) / (M - 1)); };
  const double tolerance = 4 * std::sqrt(1.0 / (2 * (M - 1)) + 1.0 / (2.0 * (n - 2) * M));
  const double reported_b = std::sqrt(sum_se_b2 / M), reported_la = std::sqrt(sum_se_la2 / M);
  EXPECT_NEAR(spread(sum_b, sum_b2) / reported_b, 1.0, tolerance);
  EXPECT_NEAR(spread(sum_la, sum_la2) / reported_la, 1.0, tolerance);
  // And the reported errors are the true ones (sigma known here).
  double se_log_a = 0, se_b = 0;
  true_errors(x, sigma, se_log_a, se_b);
  EXPECT_NEAR(reported_b / se_b, 1.0, tolerance);
  EXPECT_NEAR(reported_la / se_log_a, 1.0, tolerance);
}

TEST(StudyPowerLaw, FewerThanThreeUsablePointsIsNoFit) {
  // Zero and negative y (theta_d equal to theta_s, or on the wrong side) cannot enter a log fit.
  const PowerLawFit f = fit_power_law({1e-4, 1e-3, 1e-2, 2e-2}, {0.1, 0.0, -0.2, 0.3});
  EXPECT_FALSE(f.fitted);
  EXPECT_EQ(f.points, 2u);
  EXPECT_NE(f.note.find("not enough points"), std::string::npos);
}

}  // namespace
