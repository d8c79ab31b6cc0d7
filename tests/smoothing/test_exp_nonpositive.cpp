// exp_nonpositive against std::exp: the Gaussian kernel's inline exponential must be as exact
// as the library's (within 2 ulp, the bound its derivation gives: < 0.05 ulp of truncation,
// about 1 ulp from the Horner sum and the final product), exact where it should be, and
// monotone, so that W stays a decreasing function of r.
#include "smoothing/exp_nonpositive.hpp"
#include "smoothing/gaussian.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace capsph {
namespace {

// Distance in units in the last place between two positive doubles.
std::int64_t ulp_distance(double a, double b) {
  std::int64_t ia, ib;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  return ia > ib ? ia - ib : ib - ia;
}

TEST(ExpNonpositive, WithinTwoUlpOfStdExpOnItsDomain) {
  std::int64_t worst = 0;
  double worst_x = 0;
  const int n = 2000000;
  for (int k = 0; k <= n; ++k) {
    const double x = -708.0 * k / n;
    const std::int64_t d = ulp_distance(exp_nonpositive(x), std::exp(x));
    if (d > worst) {
      worst = d;
      worst_x = x;
    }
  }
  EXPECT_LE(worst, 2) << "at x = " << worst_x;
}

TEST(ExpNonpositive, ExactAtZero) {
  EXPECT_EQ(exp_nonpositive(0.0), 1.0);
  EXPECT_EQ(exp_nonpositive(-0.0), 1.0);
}

TEST(ExpNonpositive, MonotoneAcrossReductionBoundaries) {
  // The reduction switches m at x = -(m + 1/2) ln2: check both sides of every switch.
  for (int m = 0; m < 1020; ++m) {
    double x = -(m + 0.5) * std::log(2.0);
    for (int s = 0; s < 64; ++s) x = std::nextafter(x, HUGE_VAL);
    double previous = exp_nonpositive(x);
    for (int s = 0; s < 128; ++s) {  // 128 consecutive doubles, downwards through the switch
      x = std::nextafter(x, -HUGE_VAL);
      const double value = exp_nonpositive(x);
      EXPECT_LE(value, previous) << "x = " << x;
      previous = value;
    }
  }
}

TEST(ExpNonpositive, GaussianKernelMatchesItsFormula) {
  const GaussianKernel w(1.3e-3);
  for (int k = 0; k < 3000; ++k) {
    const double r = 3 * w.h * k / 3000;
    const double expected = std::exp(-(r / w.h) * (r / w.h)) / (M_PI * w.h * w.h);
    // 1e-14: the two formulas round q^2 <= 9 differently by a few ulp of 9 (1.8e-15 each),
    // which exp turns into the same relative error.
    EXPECT_NEAR(w.value(r), expected, 1e-14 * expected) << "r = " << r;
  }
  EXPECT_EQ(w.value(3 * w.h), 0.0);
}

}  // namespace
}  // namespace capsph
