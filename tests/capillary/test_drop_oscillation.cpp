// Mode-2 oscillation of a free 2D drop (cases/drop_oscillation.toml, docs/method.md section 8):
// T = 2 pi sqrt(rho R^3 / (6 sigma)) with the calibrated sigma = 0.073 N/m.
//
// Resolution: the case's, L0 = 25 um, R = 14 L0 (615 particles): the smallest drop whose
// Laplace pressure is still calibrated (12-20 L0, test_laplace.cpp); at L0 = 50 um it would be
// 7 L0, barely one pair-force range (6 L0) from centre to surface. The deformation
// (Ixx - Iyy)/(Ixx + Iyy) is sampled every 25 us for 3.5 ms (~4300 steps, ~10 s on one core)
// and a damped cosine is fitted from its first crossing of the circle on (1.5 periods): the
// first quarter-period is stiffened by the initial perfect lattice (see the case file).
#include "analysis/drop_analysis.hpp"
#include "scene/particle_builder.hpp"
#include "scene/scene_reader.hpp"
#include "solver/simulation.hpp"
#include "support/backends.hpp"
#include "support/case_files.hpp"

#include <cmath>
#include <cstdio>

namespace {

using namespace capsph;

template <class ExecSpace>
class DropOscillationTest : public ::testing::Test {};
TYPED_TEST_SUITE(DropOscillationTest, capsph::testing::Backends, capsph::testing::BackendName);

TYPED_TEST(DropOscillationTest, PeriodOfModeTwo) {
  const Scene scene = read_scene(capsph::testing::case_path("drop_oscillation.toml"), {});
  const double sigma = 0.073;
  const double mu = scene.materials.at(0).viscosity;
  Simulation<TypeParam> sim(scene, build_particles(scene));
  std::vector<double> t, d;
  double radius = 0, density = 0, max_speed = 0;
  double next = 0;
  while (sim.time() < 3.5e-3) {
    if (sim.time() >= next) {
      const DropMeasurement m = measure_drop(sim.host_state(), scene);
      t.push_back(sim.time());
      d.push_back(m.deformation);
      radius += m.radius_area;
      density += m.core_density;
      max_speed = std::fmax(max_speed, m.max_speed);
      next += 2.5e-5;
    }
    sim.step();
  }
  radius /= t.size();
  density /= t.size();
  // Inviscid 2D theory at the drop's equimolar radius and its (compressed) core density.
  const double period =
      2 * 3.14159265358979323846 * std::sqrt(density * radius * radius * radius / (6 * sigma));
  std::size_t first = 1;
  while (first < d.size() && (d[first - 1] > 0) == (d[first] > 0)) ++first;
  ASSERT_LT(first + 8, d.size()) << "the drop never crosses the circle";
  const std::vector<double> t_free(t.begin() + first, t.end()), d_free(d.begin() + first, d.end());
  const DampedOscillation fit = fit_damped_oscillation(t_free, d_free);
  const double crossings = period_from_crossings(t, d);
  ASSERT_TRUE(fit.valid);
  std::printf(
      "drop oscillation: R %.4e m, rho %.1f; period: fit %.4e s (decay %.0f 1/s, offset "
      "%.4f, amplitude %.3f, rms %.1e), zero crossings %.4e s, theory %.4e s: %+.2f %%; "
      "peak speed %.3f m/s (mu|u|/sigma %.1e), %ld steps\n",
      radius, density, fit.period, fit.decay_rate, fit.offset, fit.amplitude, fit.rms_residual,
      crossings, period, 100 * (fit.period / period - 1), max_speed, mu * max_speed / sigma,
      sim.steps());
  // The tolerance, 10 % (measured -3.7 % on this window; -1.4 % on 0.64-3.65 ms and
  // 0.0 % on 0.64-6 ms in a longer run of the case). Viscosity shifts the period by < 0.5 %,
  // the amplitude (a/b = 1.32) by ~1 %; the cosine of range 4 L0 never crosses the circle and
  // the spline of range 4 L0 is 15-25 % short (docs/capillary.md).
  EXPECT_NEAR(fit.period, period, 0.10 * period);
  // It oscillates about the circle: the fitted offset is small against the start (0.27).
  EXPECT_LT(std::fabs(fit.offset), 0.03);
  // Decays at roughly the viscous rate 2 n (n - 1) nu / R^2 = 340 1/s (order of magnitude only:
  // the particle noise and the shear modulus add their own damping; measured 270-340 1/s).
  EXPECT_GT(fit.decay_rate, 50);
  EXPECT_LT(fit.decay_rate, 2000);
}

}  // namespace
