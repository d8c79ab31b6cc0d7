// Steady-angle detection (study/steady_angle.hpp) on synthetic theta(t): an exponential approach
// theta = 60 + 30 exp(-t/tau) is steady only in a window well past it; a linear drift is steady
// exactly when its change over the window is below the tolerance.
#include "study/steady_angle.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using capsph::window_statistics;

struct Signal {
  std::vector<double> t, theta;
};

template <class F>
Signal sample(double dt, double end, F f) {
  Signal s;
  for (int i = 0; i * dt <= end; ++i) {
    s.t.push_back(i * dt);
    s.theta.push_back(f(i * dt));
  }
  return s;
}

TEST(StudySteadyAngle, ExponentialApproachIsSteadyOnlyPastIt) {
  const double tau = 1e-3;
  const Signal s = sample(1e-5, 0.02, [&](double t) { return 60 + 30 * std::exp(-t / tau); });
  // Window [0.5, 2] tau: theta falls by 30 (e^-0.5 - e^-2) = 14 degrees: not steady.
  const auto early = window_statistics(s.t, s.theta, 0.5 * tau, 2 * tau, 2.0);
  EXPECT_FALSE(early.steady);
  EXPECT_LT(early.trend_change, -8.0);
  // Window [10, 20] tau: the remaining change is 30 e^-10 = 1.4e-3 degrees: steady, at 60.
  const auto late = window_statistics(s.t, s.theta, 10 * tau, 20 * tau, 2.0);
  EXPECT_TRUE(late.steady);
  EXPECT_NEAR(late.mean, 60.0, 30 * std::exp(-10.0));
  EXPECT_LT(late.std_dev, 30 * std::exp(-10.0));
  EXPECT_EQ(late.samples, 1001u);
}

TEST(StudySteadyAngle, LinearDriftAgainstTheTolerance) {
  // theta = 50 + k t over a window of 0.01 s changes by k 0.01 exactly (least squares on a line).
  for (const double change : {1.9, 2.1}) {
    const double k = change / 0.01;
    const Signal s = sample(1e-4, 0.03, [&](double t) { return 50 + k * t; });
    const auto w = window_statistics(s.t, s.theta, 0.02, 0.03, 2.0);
    EXPECT_NEAR(w.trend_change, change, 1e-9);
    EXPECT_EQ(w.steady, change < 2.0) << change;
  }
}

TEST(StudySteadyAngle, ScatterWithoutTrendIsSteady) {
  // +-1 degree alternating about 70: mean 70, sample std 1 * sqrt(n/(n-1)), no trend.
  const Signal s = sample(1e-4, 0.01, [](double t) {
    return 70 + ((static_cast<long>(std::lround(t / 1e-4)) % 2) ? 1.0 : -1.0);
  });
  const auto w = window_statistics(s.t, s.theta, 0.0, 0.0099 + 1e-9, 0.5);
  ASSERT_EQ(w.samples, 100u);
  EXPECT_NEAR(w.mean, 70.0, 1e-12);
  EXPECT_NEAR(w.std_dev, std::sqrt(100.0 / 99.0), 1e-12);
  EXPECT_TRUE(w.steady);
}

TEST(StudySteadyAngle, TooFewSamplesIsNotSteady) {
  const auto w = window_statistics({0.0, 1.0}, {5.0, 5.0}, 0.0, 1.0, 2.0);
  EXPECT_EQ(w.samples, 2u);
  EXPECT_FALSE(w.steady);
  const auto none = window_statistics({0.0, 1.0}, {5.0, 5.0}, 2.0, 3.0, 2.0);
  EXPECT_EQ(none.samples, 0u);
  EXPECT_TRUE(std::isnan(none.mean));
}

}  // namespace
