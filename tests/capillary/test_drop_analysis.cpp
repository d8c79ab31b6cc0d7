// The drop measurements (analysis/drop_analysis.hpp) and the continuum estimates of the
// calibration (calibration/calibration_sigma.hpp) on synthetic particle states whose answers are
// known: lattice discs, squares and ellipses at rest with a prescribed pressure. Host only, no
// time stepping; the physics tests of this folder rely on these.
#include "analysis/drop_analysis.hpp"
#include "scene/pair_force.hpp"
#include "calibration/calibration_sigma.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

namespace {

using namespace capsph;

constexpr double pi = 3.14159265358979323846;
constexpr double L0 = 2.5e-5;

Scene drop_scene() {
  Scene s;
  s.spacing = L0;
  s.h_over_spacing = 1.3;
  s.domain = Box{-2e-3, -2e-3, 2e-3, 2e-3};
  Material m;
  m.name = "liquid";
  m.density = 1000;
  m.sound_speed = 15;
  s.materials = {m};
  return s;
}

// Lattice sites (i + 1/2) L0 inside `inside`, at rest, density rho0, pressure p.
ParticleState<Kokkos::HostSpace> lattice(const std::function<bool(double, double)>& inside,
                                         double p) {
  std::vector<std::array<double, 2>> sites;
  for (int j = -80; j < 80; ++j)
    for (int i = -80; i < 80; ++i) {
      const double x = (i + 0.5) * L0, y = (j + 0.5) * L0;
      if (inside(x, y)) sites.push_back({x, y});
    }
  ParticleState<Kokkos::HostSpace> s(sites.size());
  for (std::size_t k = 0; k < sites.size(); ++k) {
    s.x(k) = sites[k][0];
    s.y(k) = sites[k][1];
    s.vx(k) = s.vy(k) = s.ax(k) = s.ay(k) = 0;
    s.rho(k) = 1000;
    s.p(k) = p;
    s.mass(k) = 1000 * L0 * L0;
    s.surface_nx(k) = s.surface_ny(k) = s.surface_depth(k) = 0;
    s.material(k) = 0;
    s.kind(k) = static_cast<int>(ParticleKind::fluid);
    s.group(k) = -1;
    s.id(k) = static_cast<int>(k);
  }
  return s;
}

TEST(DropAnalysis, LatticeDiscRadiiCircularityAndPressure) {
  const double R = 20 * L0;
  const Scene scene = drop_scene();
  auto s = lattice([&](double x, double y) { return std::hypot(x, y) <= R; }, 100.0);
  s.vx(7) = 0.01;  // one moving particle: the peak speed
  const DropMeasurement m = measure_drop(s, scene);
  // N L0^2 = pi R^2 up to the lattice's boundary rounding (1264 sites for 1256.6).
  EXPECT_NEAR(m.radius_area, R, 0.005 * R);
  EXPECT_NEAR(m.cx, 0, 1e-12);
  EXPECT_NEAR(m.cy, 0, 1e-12);
  // Interface particle centres lie about half a spacing inside the edge.
  ASSERT_TRUE(m.interface_circle.valid);
  EXPECT_NEAR(m.interface_circle.radius, R - 0.5 * L0, 0.5 * L0);
  // A lattice disc's outline is R to within a spacing in every direction.
  EXPECT_GT(m.circularity, 1 - 1.0 / 20);
  EXPECT_LT(m.modes[4], 0.003);
  EXPECT_NEAR(m.core_pressure, 100, 1e-9);
  // For a uniform pressure the virial of the SPH pressure forces is that pressure: the
  // Gaussian's second moment sum_j W r^2 L0^2 = h^2, exact to the truncation at 3h (1e-3).
  EXPECT_NEAR(m.core_virial_pressure, 100, 0.2);
  EXPECT_DOUBLE_EQ(m.max_speed, 0.01);
  EXPECT_NEAR(spurious_capillary_number(m, 0.1, 0.073), 0.1 * 0.01 / 0.073, 1e-15);
  EXPECT_NEAR(m.deformation, 0, 1e-12);  // the disc is symmetric under x <-> y
  // rho = rho0 everywhere: no correction of the area.
  EXPECT_DOUBLE_EQ(m.core_density, 1000);
}

TEST(DropAnalysis, SquareAndEllipseShapes) {
  const Scene scene = drop_scene();
  const double half = 20 * L0;
  const DropMeasurement sq = measure_drop(
      lattice([&](double x, double y) { return std::fabs(x) < half && std::fabs(y) < half; }, 0),
      scene);
  // R(theta) runs from the half-side to the half-diagonal: 1/sqrt(2), raised a little because
  // the bins are 10 degrees wide (the outermost particle of a bin next to an axis is off-axis).
  EXPECT_NEAR(sq.circularity, 1 / std::sqrt(2.0), 0.03);
  EXPECT_NEAR(sq.radius_area, 2 * half / std::sqrt(pi), 1e-9);
  // Its corners are mode 4: R(theta) = (L/2)/max(|cos|, |sin|) has a 4-fold Fourier
  // amplitude of 0.075 of its mean (36 bins); no odd modes by symmetry.
  EXPECT_NEAR(sq.modes[4], 0.075, 0.005);
  EXPECT_LT(sq.modes[1], 1e-12);
  EXPECT_DOUBLE_EQ(sq.modes[0], 1);
  // Ellipse with semi-axes a, b: (Ixx - Iyy)/(Ixx + Iyy) = (a^2 - b^2)/(a^2 + b^2).
  const double a = 30 * L0, b = 20 * L0;
  const DropMeasurement el = measure_drop(
      lattice([&](double x, double y) { return x * x / (a * a) + y * y / (b * b) <= 1; }, 0),
      scene);
  EXPECT_NEAR(el.deformation, (a * a - b * b) / (a * a + b * b), 0.01);
  EXPECT_NEAR(el.deformation_magnitude, el.deformation, 1e-12);
}

// The pair-force virial of a lattice at rest against the continuum estimate
// P_vir = (pi n^2/2) s int r^2 F dr: the lattice sum and the integral differ by the
// discreteness of the sum (1.4 % for the cosine of range 4 L0, measured by an independent
// Python lattice sum), so 3 %.
TEST(DropAnalysis, PairForceVirialMatchesContinuumEstimate) {
  Scene scene = drop_scene();
  PairForce pf;
  pf.shape = PairForceShape::cosine;
  pf.range = 4 * L0;
  pf.strength = {6.0e-3};
  set_pair_force(scene, pf);
  const auto s = lattice([&](double x, double y) { return std::hypot(x, y) <= 30 * L0; }, 0);
  const DropMeasurement m = measure_drop(s, scene);
  const double estimate = continuum_virial_pressure(pf, L0, 6.0e-3);
  EXPECT_LT(estimate, 0);
  EXPECT_NEAR(m.core_virial_pressure, estimate, 0.03 * std::fabs(estimate));
}

// docs/method.md section 3: for the cosine, sigma = 0.04757 n^2 s h_p^4 and
// P_vir = -6.38 sigma/h_p (both rounded to 4 and 3 digits there).
TEST(Calibration, ContinuumEstimatesOfTheCosine) {
  PairForce pf;
  pf.shape = PairForceShape::cosine;
  pf.range = 4 * L0;
  const double s = 6.0e-3, n = 1 / (L0 * L0);
  const double sigma = continuum_surface_tension(pf, L0, s);
  EXPECT_NEAR(sigma, 0.04757 * n * n * s * std::pow(pf.range, 4), 1e-4 * sigma);
  EXPECT_NEAR(continuum_virial_pressure(pf, L0, s), -6.38 * sigma / pf.range,
              1e-3 * 6.38 * sigma / pf.range);
  // Inverse: the strength for 0.073 N/m is 6.0e-3 N/m at ratio 1, and scales with 1/ratio.
  EXPECT_NEAR(strength_for_surface_tension(0.073, pf, L0, 1), 5.995e-3, 1e-6);
  EXPECT_NEAR(strength_for_surface_tension(0.073, pf, L0, 1.25),
              strength_for_surface_tension(0.073, pf, L0, 1) / 1.25, 1e-15);
  PairForce none;
  EXPECT_THROW(continuum_surface_tension(none, L0, s), std::invalid_argument);
}

TEST(Calibration, LineFitAndPeriod) {
  // y = 0.07 x + 5 exactly, then with one point off by 1.
  std::vector<double> r{3e-4, 4e-4, 6e-4}, jump;
  for (double v : r) jump.push_back(0.07 / v + 5);
  LineFit f = fit_laplace(r, jump);
  ASSERT_TRUE(f.valid);
  EXPECT_NEAR(f.slope, 0.07, 1e-12);
  EXPECT_NEAR(f.intercept, 5, 1e-9);
  EXPECT_NEAR(f.rms_residual, 0, 1e-9);
  jump[1] += 1;
  f = fit_laplace(r, jump);
  EXPECT_GT(f.slope_error, 0);
  EXPECT_FALSE(fit_line({1}, {2}).valid);

  // A damped cosine of period 2.5 ms sampled every 0.05 ms: the crossings are interpolated
  // linearly, accurate to ~(dt/T)^2 of the period.
  std::vector<double> t, d;
  for (int k = 0; k < 200; ++k) {
    t.push_back(k * 5e-5);
    d.push_back(std::exp(-100 * t.back()) * std::cos(2 * pi * t.back() / 2.5e-3));
  }
  EXPECT_NEAR(period_from_crossings(t, d), 2.5e-3, 1e-3 * 2.5e-3);
  EXPECT_EQ(period_from_crossings({0, 1}, {1, 2}), 0);

  // The same with an offset of a fifth of the amplitude: the crossings of zero alternate short
  // and long half-periods, the damped-oscillation fit recovers period, decay and offset (to
  // the grid refinement, 1e-3).
  for (double& v : d) v += 0.2;
  const DampedOscillation osc = fit_damped_oscillation(t, d);
  ASSERT_TRUE(osc.valid);
  EXPECT_NEAR(osc.period, 2.5e-3, 1e-3 * 2.5e-3);
  EXPECT_NEAR(osc.decay_rate, 100, 1);
  EXPECT_NEAR(osc.offset, 0.2, 1e-3);
  EXPECT_NEAR(osc.amplitude, 1, 1e-2);
  std::printf("damped oscillation fit: period %.6e s, decay %.3f 1/s, offset %.5f\n", osc.period,
              osc.decay_rate, osc.offset);
}

}  // namespace
