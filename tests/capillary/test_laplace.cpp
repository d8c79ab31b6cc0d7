// Laplace law, 2D: a drop of radius R in vacuum has the interior pressure sigma/R
// (docs/method.md section 8). calibrate_surface_tension() runs cases/laplace_drop.toml at three
// radii and fits the core pressure against 1/R; the slope is the measured sigma, which must be
// the 0.073 N/m the case's strength was calibrated for (docs/capillary.md: the strength is the
// continuum estimate for 0.073 N/m, 3.818e-2 N/m, divided by the ratio 1.027 measured on a
// 12-18-24 L0 series).
//
// Resolution: the case's own, L0 = 25 um with the pair-force range 6 L0. The radii are 12, 16
// and 20 L0: the smallest whose core (r < R/2) stays a pair-force range plus the kernel support
// away from the surface (the interior pressure is uniform to 1 % there, docs/capillary.md); a
// coarser L0 at the same R/L0 costs as many steps (the time step scales with L0), so this is the
// cheapest series that measures sigma. 2500 particles, 1750 steps per drop: ~15 s on one core.
#include "calibration/calibration_sigma.hpp"
#include "scene/pair_force.hpp"
#include "scene/scene_reader.hpp"
#include "support/backends.hpp"
#include "support/case_files.hpp"

#include <cmath>
#include <cstdio>

namespace {

using namespace capsph;

template <class ExecSpace>
class LaplaceTest : public ::testing::Test {};
TYPED_TEST_SUITE(LaplaceTest, capsph::testing::Backends, capsph::testing::BackendName);

TYPED_TEST(LaplaceTest, PressureJumpIsSigmaOverR) {
  const Scene scene = read_scene(capsph::testing::case_path("laplace_drop.toml"), {});
  const double L0 = scene.spacing, sigma = 0.073, mu = scene.materials.at(0).viscosity;
  CalibrationSettings settings;
  settings.radii = {12 * L0, 16 * L0, 20 * L0};
  const SigmaCalibration cal = calibrate_surface_tension<TypeParam>(scene, settings);

  double max_speed = 0;
  for (const LaplaceDrop& d : cal.drops) {
    const DropMeasurement& m = d.measured;
    max_speed = std::fmax(max_speed, m.max_speed);
    std::printf(
        "Laplace drop R = %.1f L0: R_area %.4e m, core %zu particles, rho %.2f, P_total %.2f Pa "
        "(sigma/R %.2f), P_eos %.1f Pa, circularity %.3f, mu|u|max/sigma %.2e, %zu samples, "
        "%ld steps\n",
        d.radius / L0, m.radius_area, m.core_particles, m.core_density, m.core_virial_pressure,
        sigma / m.radius_area, m.core_pressure, m.circularity,
        spurious_capillary_number(m, mu, sigma), d.samples, d.steps);
  }
  const LineFit& f = cal.virial_fit;
  std::printf(
      "Laplace fit, total pressure: sigma = %.5f +- %.5f N/m, intercept %.2f Pa, rms %.2f "
      "Pa; EOS pressure: slope %.5f N/m, intercept %.1f Pa\n",
      f.slope, f.slope_error, f.intercept, f.rms_residual, cal.eos_fit.slope,
      cal.eos_fit.intercept);
  std::printf(
      "calibration: measured %.5f N/m / continuum estimate %.5f N/m = %.4f; peak "
      "spurious velocity mu|u|max/sigma = %.2e\n",
      cal.measured_sigma, cal.estimated_sigma, cal.ratio, mu * max_speed / sigma);

  ASSERT_TRUE(f.valid);
  // The tolerance: the slope within 5 % of the sigma the strength was calibrated for.
  // Measured 0.0733 +- 0.0005 here, 0.0731 on four drops of 12-24 L0 (scripts/
  // figures_capillary.py), so the 5 % is not fitted to one series.
  EXPECT_NEAR(f.slope, sigma, 0.05 * sigma);
  // A straight line: residuals below 2 % of the smallest jump (measured 0.3 Pa on 146 Pa).
  const double smallest = sigma / cal.drops.back().measured.radius_area;
  EXPECT_LT(f.rms_residual, 0.02 * smallest);
  // The total (mechanical) pressure has no offset at infinite radius: |intercept| below 5 %
  // of the smallest jump (measured -2.8 Pa on 146 Pa). The EOS pressure alone is offset by
  // the cohesive virial, which the EOS balances: the continuum estimate -3152 Pa assumes the
  // lattice density and a pair correlation of 1, the measured offset is 3373 Pa (1.07 times),
  // so within 20 %.
  EXPECT_LT(std::fabs(f.intercept), 0.05 * smallest);
  const double p_vir =
      continuum_virial_pressure(*pair_force_of(scene), L0, pair_force_of(scene)->strength.at(0));
  EXPECT_NEAR(cal.eos_fit.intercept, std::fabs(p_vir), 0.2 * std::fabs(p_vir));
  // The ratio the case's strength was set with (docs/capillary.md), to the same 5 %
  // (measured 1.031).
  EXPECT_NEAR(cal.ratio, 1.027, 0.05 * 1.027);
  // Spurious currents at rest: reported above; a bound that fails only on a broken balance
  // (measured 6.6e-3 to 7.7e-3: 4.8-5.6 mm/s with mu = 0.1 Pa s).
  EXPECT_LT(mu * max_speed / sigma, 2e-2);
}

}  // namespace
