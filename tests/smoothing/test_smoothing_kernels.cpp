// Smoothing kernels: normalisation, first moment and gradient (docs/method.md section 2).
//
// Tolerances come from the Poisson summation formula. For a radial kernel W with 2D Fourier
// transform What(k) = 2 pi int W(r) J0(2 pi k r) r dr, a lattice of spacing L0 gives
//   sum_j L0^2 W(x - x_j)         = sum_m What(|m|/L0) cos(2 pi m.x/L0),
//   sum_j L0^2 (x_j - x) W(x - x_j) has magnitude <= sum_{m != 0} |What'(|m|/L0)| / (2 pi),
// so |zeroth moment - 1| <= (1 - What(0)) + sum_{m != 0} |What(|m|/L0)|, where 1 - What(0) is
// the truncation loss: e^-9 for the Gaussian cut at 3h (checked analytically below), 0 for the
// compactly supported splines. The bounds are computed by quadrature of the kernel as coded.
#include "smoothing/smoothing_kernel.hpp"
#include "support/backends.hpp"

#include <cmath>
#include <cstdio>
#include <random>

namespace {

using namespace capsph;
constexpr double pi = 3.14159265358979323846;

// Composite Simpson over [0, support] of g(r); breakpoints of the kernels (q = 1, 2, 3) fall on
// nodes because the panel count is a multiple of 6.
template <class Kernel, class G>
double radial_integral(const Kernel& w, G g) {
  const int panels = 3000;  // Simpson error ~ (support/panels)^4 W^(4): < 1e-12
  const double a = 0, b = w.support(), step = (b - a) / panels;
  // The left limit at the support: the truncated Gaussian jumps to zero there.
  double sum = g(a) + g(std::nextafter(b, a));
  for (int i = 1; i < panels; ++i) sum += (i % 2 ? 4 : 2) * g(a + i * step);
  return sum * step / 3;
}

template <class Kernel>
double fourier(const Kernel& w, double k) {
  return radial_integral(w, [&](double r) {
    return 2 * pi * w.value(r) * std::cyl_bessel_j(0.0, 2 * pi * k * r) * r;
  });
}
template <class Kernel>
double fourier_derivative(const Kernel& w, double k) {
  return radial_integral(w, [&](double r) {
    return -4 * pi * pi * w.value(r) * std::cyl_bessel_j(1.0, 2 * pi * k * r) * r * r;
  });
}

// Sums over the reciprocal lattice m != 0 up to |m_x|,|m_y| <= 8 (the transforms have decayed
// by several orders there; What depends on |m| only, so each radius is computed once).
template <class Kernel, class F>
double reciprocal_sum(const Kernel& w, double L0, F transform) {
  double sum = 0;
  for (int mx = 0; mx <= 8; ++mx)
    for (int my = 0; my <= mx; ++my) {
      if (mx == 0 && my == 0) continue;
      const int multiplicity = (my == 0 || my == mx) ? 4 : 8;
      sum += multiplicity * std::fabs(transform(w, std::hypot(mx, my) / L0));
    }
  return sum;
}

template <class Kernel, class ExecSpace>
struct LatticeMoments {
  Kernel w;
  double L0, px, py;
  int half;  // lattice points -half..half in each direction around the origin
  KOKKOS_INLINE_FUNCTION void operator()(const int k, double& m0, double& m1x, double& m1y) const {
    const int side = 2 * half + 1;
    const double xj = (k % side - half) * L0, yj = (k / side - half) * L0;
    const double rx = xj - px, ry = yj - py;
    const double wv = L0 * L0 * w.value(math::sqrt(rx * rx + ry * ry));
    m0 += wv;
    m1x += rx * wv;
    m1y += ry * wv;
  }
};

template <class ExecSpace>
class SmoothingKernelTest : public ::testing::Test {};
TYPED_TEST_SUITE(SmoothingKernelTest, capsph::testing::Backends, capsph::testing::BackendName);

template <class ExecSpace, class Kernel>
void check_lattice_moments(double loss) {
  const double L0 = 1.0;
  for (double ratio : {1.0, 1.1, 1.2, 1.3, 1.4, 1.5}) {
    const Kernel w(ratio * L0);
    SCOPED_TRACE(std::string(Kernel::name) + " h/L0 = " + std::to_string(ratio));
    // Continuous normalisation (non-circular anchor for the lattice bound).
    EXPECT_NEAR(fourier(w, 0.0), 1.0 - loss, 1e-9);

    const double bound0 = loss + reciprocal_sum(w, L0, fourier<Kernel>);
    const double bound1 = reciprocal_sum(w, L0, fourier_derivative<Kernel>) / (2 * pi);
    const int half = static_cast<int>(std::ceil(w.support() / L0)) + 2;
    const int points = (2 * half + 1) * (2 * half + 1);
    // On a lattice site and at off-lattice points (where the first moment need not vanish).
    for (auto p : {std::pair<double, double>{0, 0}, {0.3, 0.2}, {0.5, 0.5}, {0.13, 0.41}}) {
      double m0 = 0, m1x = 0, m1y = 0;
      Kokkos::parallel_reduce(
          Kokkos::RangePolicy<ExecSpace>(0, points),
          LatticeMoments<Kernel, ExecSpace>{w, L0, p.first * L0, p.second * L0, half}, m0, m1x,
          m1y);
      if (p.first == 0 && p.second == 0)
        std::printf("%-12s h/L0 %.1f: |sum W - 1| = %.3e (bound %.3e), |first moment| bound %.3e\n",
                    Kernel::name, ratio, std::fabs(m0 - 1), bound0, bound1);
      EXPECT_LE(std::fabs(m0 - 1), 1.01 * bound0 + 1e-12) << "at " << p.first << "," << p.second;
      EXPECT_LE(std::hypot(m1x, m1y), 1.01 * bound1 * L0 + 1e-12);
    }
  }
}

TYPED_TEST(SmoothingKernelTest, GaussianMomentsOnLattice) {
  check_lattice_moments<TypeParam, GaussianKernel>(std::exp(-9.0));
}
TYPED_TEST(SmoothingKernelTest, CubicSplineMomentsOnLattice) {
  check_lattice_moments<TypeParam, CubicSplineKernel>(0.0);
}
TYPED_TEST(SmoothingKernelTest, WendlandC2MomentsOnLattice) {
  check_lattice_moments<TypeParam, WendlandC2Kernel>(0.0);
}

// The lattice bound must be tight enough to fail on a wrong kernel: at h/L0 = 1.5 it is below
// 1 % for every kernel, so a 1 % error in a normalisation constant fails the moment test.
TYPED_TEST(SmoothingKernelTest, LatticeBoundIsSharp) {
  auto check = [](auto w, double loss) {
    using K = decltype(w);
    EXPECT_LT(loss + reciprocal_sum(w, 1.0, fourier<K>), 0.01) << K::name;
  };
  check(GaussianKernel(1.5), std::exp(-9.0));
  check(CubicSplineKernel(1.5), 0.0);
  check(WendlandC2Kernel(1.5), 0.0);
}

template <class Kernel, class MemorySpace>
struct GradientPair {
  Kernel w;
  Kokkos::View<double* [4], MemorySpace> out;
  Kokkos::View<double* [2], MemorySpace> r;
  KOKKOS_INLINE_FUNCTION void operator()(const int k) const {
    const double rx = r(k, 0), ry = r(k, 1);
    const double fi = w.gradient_factor(math::sqrt(rx * rx + ry * ry));
    const double fj = w.gradient_factor(math::sqrt((-rx) * (-rx) + (-ry) * (-ry)));
    out(k, 0) = rx * fi;  // grad_i W_ij
    out(k, 1) = ry * fi;
    out(k, 2) = (-rx) * fj;  // grad_j W_ji
    out(k, 3) = (-ry) * fj;
  }
};

template <class ExecSpace, class Kernel>
void check_gradient() {
  const Kernel w(1.3);
  const int n = 2000;
  using Space = typename ExecSpace::memory_space;
  Kokkos::View<double* [2], Space> r("r", n);
  Kokkos::View<double* [4], Space> out("out", n);
  auto rh = Kokkos::create_mirror_view(r);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-w.support(), w.support());
  for (int k = 0; k < n; ++k) {
    rh(k, 0) = u(rng);
    rh(k, 1) = u(rng);
  }
  Kokkos::deep_copy(r, rh);
  Kokkos::parallel_for(Kokkos::RangePolicy<ExecSpace>(0, n),
                       GradientPair<Kernel, Space>{w, out, r});
  auto oh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), out);
  double max_slope = 0;
  for (double q = 0; q < Kernel::support_factor; q += 1e-3)
    max_slope = std::fmax(max_slope, std::fabs(q * w.h * w.gradient_factor(q * w.h)));
  for (int k = 0; k < n; ++k) {
    // Antisymmetry is exact: the same |r| and the negated vector.
    EXPECT_EQ(oh(k, 0), -oh(k, 2));
    EXPECT_EQ(oh(k, 1), -oh(k, 3));
    // Against a central difference of W (error ~ delta^2 W''' + eps W / delta ~ 1e-10 relative).
    const double dist = std::hypot(rh(k, 0), rh(k, 1));
    if (dist > w.support() - 1e-3 * w.h) continue;  // the Gaussian's truncation jump
    const double delta = 1e-6 * w.h;
    const double slope = (w.value(dist + delta) - w.value(dist - delta)) / (2 * delta);
    EXPECT_NEAR(dist * w.gradient_factor(dist), slope, 1e-8 * max_slope) << "r = " << dist;
  }
}

TYPED_TEST(SmoothingKernelTest, GradientAntisymmetricAndMatchesDerivative) {
  check_gradient<TypeParam, GaussianKernel>();
  check_gradient<TypeParam, CubicSplineKernel>();
  check_gradient<TypeParam, WendlandC2Kernel>();
}

}  // namespace
