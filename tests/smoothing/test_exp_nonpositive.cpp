// exp_nonpositive against std::exp: the Gaussian kernel's inline exponential must be as exact
// as the library's (within 2 ulp, the bound its derivation gives: < 0.05 ulp of truncation,
// about 1 ulp from the Horner sum and the final product), exact where it should be, and
// monotone, so that W stays a decreasing function of r. The same for its float version and the
// kernels evaluated in float (mixed and float precision, core/precision.hpp).
#include "smoothing/exp_nonpositive.hpp"
#include "smoothing/smoothing_kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace capsph {
namespace {

// Distance in units in the last place between two positive numbers of type F.
template <class F>
long long ulp_distance(F a, F b) {
  using Bits = std::conditional_t<sizeof(F) == 8, std::int64_t, std::int32_t>;
  Bits ia, ib;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  return ia > ib ? ia - ib : ib - ia;
}

// Largest ulp distance of exp_nonpositive from std::exp on n + 1 points of [lowest, 0].
template <class F>
void expect_within_two_ulp(const F lowest) {
  long long worst = 0;
  F worst_x = 0;
  const int n = 2000000;
  for (int k = 0; k <= n; ++k) {
    const F x = lowest * static_cast<F>(k) / static_cast<F>(n);
    const long long d = ulp_distance(exp_nonpositive(x), std::exp(x));
    if (d > worst) {
      worst = d;
      worst_x = x;
    }
  }
  EXPECT_LE(worst, 2) << "at x = " << worst_x;
}

TEST(ExpNonpositive, WithinTwoUlpOfStdExpOnItsDomain) { expect_within_two_ulp(-708.0); }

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

// The float version (mixed and float precision): the same 2-ulp bound, from the same budget
// (truncation 0.06 ulp, Horner about 1 ulp, the final product 0.5 ulp); measured 1 ulp.
TEST(ExpNonpositiveFloat, WithinTwoUlpOfStdExpOnItsDomain) {
  expect_within_two_ulp(-87.0f);
  EXPECT_EQ(exp_nonpositive(0.0f), 1.0f);
  EXPECT_EQ(exp_nonpositive(-0.0f), 1.0f);
}

TEST(ExpNonpositiveFloat, MonotoneAcrossReductionBoundaries) {
  for (int m = 0; m < 125; ++m) {
    float x = -(m + 0.5f) * std::log(2.0f);
    for (int s = 0; s < 64; ++s) x = std::nextafter(x, HUGE_VALF);
    float previous = exp_nonpositive(x);
    for (int s = 0; s < 128; ++s) {
      x = std::nextafter(x, -HUGE_VALF);
      const float value = exp_nonpositive(x);
      EXPECT_LE(value, previous) << "x = " << x;
      previous = value;
    }
  }
}

// Below -87 the input is clamped (2^-m must stay a normal float): the result is exp(-87), never
// an infinity or NaN that a lane's mask would multiply into NaN.
TEST(ExpNonpositiveFloat, FiniteAndTinyFarOutside) {
  for (const float x : {-87.0f, -88.0f, -200.0f, -1e30f, -HUGE_VALF, std::nanf("")}) {
    const float value = exp_nonpositive(x);
    EXPECT_TRUE(std::isfinite(value)) << "x = " << x;
    EXPECT_LE(ulp_distance(value, std::exp(-87.0f)), 2) << "x = " << x;
  }
}

// Every kernel in float (the pair sums of mixed and float precision) against the same kernel in
// double: within 16 float epsilons of W(0) and of r |dW/dr| at its largest (about ten roundings
// of 0.5 eps each on values no larger than those).
TEST(FloatKernels, MatchDoubleToFloatRounding) {
  const double h = 1.3e-3;
  auto compare = [&](const auto& w, const char* name) {
    const double support = w.support();
    double w_scale = w.value(0.0), g_scale = 0;
    for (int k = 0; k <= 1000; ++k) {
      const double r = support * k / 1000;
      g_scale = std::fmax(g_scale, std::fabs(r * r * w.gradient_factor_sq(r * r)));
    }
    const double eps = std::numeric_limits<float>::epsilon();
    for (int k = 0; k <= 3000; ++k) {
      const double r = 1.01 * support * k / 3000;
      const float r2 = static_cast<float>(r * r);
      const double r2d = r2;  // the same separation in both
      EXPECT_NEAR(w.value_sq(r2), w.value_sq(r2d), 16 * eps * w_scale) << name << " r = " << r;
      EXPECT_NEAR(r2d * w.gradient_factor_sq(r2), r2d * w.gradient_factor_sq(r2d),
                  16 * eps * g_scale)
          << name << " r = " << r;
    }
  };
  compare(GaussianKernel(h), "gaussian");
  compare(CubicSplineKernel(h), "cubic_spline");
  compare(WendlandC2Kernel(h), "wendland_c2");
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
