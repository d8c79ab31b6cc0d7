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

// Rows half a row off the period boundaries (t = (i + 1/2) dt), so that every period holds
// the same rows whatever the round-off of i dt.
template <class F>
Signal sample_between(double dt, double end, F f) {
  Signal s;
  for (int i = 0; (i + 0.5) * dt <= end; ++i) {
    s.t.push_back((i + 0.5) * dt);
    s.theta.push_back(f((i + 0.5) * dt));
  }
  return s;
}

// A contact line sticking and slipping on the solid lattice: theta = 65 + 1.3 sin(2 pi t / P),
// 50 rows per period. Over two whole periods the plain trend reads the oscillation as a change
// of about -12 / (2 pi n) x 1.3 = -1.24 degrees (the least-squares slope of a sine over n
// periods; -1.20 with these rows), beyond a tolerance of 1: "not steady". The periodic
// statistics take the trend from the two period means, equal to round-off (the rows of a
// period sum the sine to zero): steady, at 65.
TEST(StudySteadyAngle, WholePeriodsAverageAStickSlipOscillation) {
  const double period = 5e-3, pi = 3.14159265358979323846;
  const Signal s = sample_between(
      period / 50, 0.05, [&](double t) { return 65 + 1.3 * std::sin(2 * pi * t / period); });
  const double end = 8 * period;
  const auto plain = window_statistics(s.t, s.theta, end - 2 * period, end, 1.0);
  EXPECT_LT(plain.trend_change, -1.1);
  EXPECT_FALSE(plain.steady);
  const auto periodic = capsph::periodic_window_statistics(s.t, s.theta, end, period, 2, 1.0);
  EXPECT_EQ(periodic.samples, 100u);
  EXPECT_NEAR(periodic.begin, end - 2 * period, 1e-15);
  EXPECT_NEAR(periodic.mean, 65.0, 1e-9);
  EXPECT_NEAR(periodic.trend_change, 0.0, 1e-9);
  EXPECT_TRUE(periodic.steady);
}

// A drift under the oscillation is still seen: theta = 60 + k t + sin, k such that the window of
// three periods changes by 1.5 degrees. Each period's rows sum the sine to zero and centre on
// the period, so the period means lie on the drift line: the trend is 1.5, above a tolerance
// of 1.
TEST(StudySteadyAngle, WholePeriodsStillSeeADrift) {
  const double period = 2e-3, pi = 3.14159265358979323846, k = 1.5 / (3 * period);
  const Signal s = sample_between(
      period / 40, 0.02, [&](double t) { return 60 + k * t + std::sin(2 * pi * t / period); });
  const auto w = capsph::periodic_window_statistics(s.t, s.theta, 9 * period, period, 3, 1.0);
  EXPECT_NEAR(w.trend_change, 1.5, 1e-9);
  EXPECT_FALSE(w.steady);
}

// The gripping wall's swing (docs/tube.md): theta = 65 + 1.5 sin(2 pi t / 4P) on top of the
// stick-slip of period P, over a window of 8 periods (two swings). The trend through the period
// means reads the swing as a change of about -6 / (pi n) x 1.5 = -1.43 degrees for n = 2 swings
// (the least-squares slope of a sine over n whole cycles; the 8 period means give -1.46):
// beyond a tolerance of 1, "not steady". Each half of the halves test holds one whole swing, so
// the halves' means are both 65 to round-off: steady.
TEST(StudySteadyAngle, HalvesSeeASwingAsSteady) {
  const double period = 2e-3, pi = 3.14159265358979323846;
  const Signal s = sample_between(period / 40, 0.04, [&](double t) {
    return 65 + 1.5 * std::sin(2 * pi * t / (4 * period)) + 0.8 * std::sin(2 * pi * t / period);
  });
  const double end = 12 * period;
  const auto trend = capsph::periodic_window_statistics(s.t, s.theta, end, period, 8, 1.0);
  EXPECT_NEAR(trend.trend_change, -1.46, 0.01);
  EXPECT_FALSE(trend.steady);
  const auto halves = capsph::halves_window_statistics(s.t, s.theta, end, period, 8, 1.0);
  EXPECT_EQ(halves.samples, trend.samples);
  EXPECT_NEAR(halves.mean, 65.0, 1e-9);
  EXPECT_NEAR(halves.trend_change, 0.0, 1e-9);
  EXPECT_TRUE(halves.steady);
}

// A drift is still seen, at half the sensitivity of the trend: the halves' centres lie half a
// window apart, so a drift that changes theta by D over the window separates them by D / 2.
// D = 3 degrees: 1.5 apart, above a tolerance of 1; D = 1.5: 0.75 apart, steady.
TEST(StudySteadyAngle, HalvesStillSeeADrift) {
  const double period = 2e-3, pi = 3.14159265358979323846;
  for (const double change : {3.0, 1.5}) {
    const double k = change / (8 * period);
    const Signal s = sample_between(
        period / 40, 0.04, [&](double t) { return 60 + k * t + std::sin(2 * pi * t / period); });
    const auto w = capsph::halves_window_statistics(s.t, s.theta, 12 * period, period, 8, 1.0);
    EXPECT_NEAR(w.trend_change, change / 2, 1e-9) << change;
    EXPECT_EQ(w.steady, change / 2 < 1.0) << change;
  }
}

// An odd number of periods has no two equal halves: never steady.
TEST(StudySteadyAngle, HalvesNeedAnEvenWindow) {
  const Signal s = sample_between(1e-4, 0.04, [](double) { return 65.0; });
  EXPECT_FALSE(capsph::halves_window_statistics(s.t, s.theta, 0.03, 2e-3, 7, 1.0).steady);
  EXPECT_TRUE(capsph::halves_window_statistics(s.t, s.theta, 0.03, 2e-3, 8, 1.0).steady);
}
