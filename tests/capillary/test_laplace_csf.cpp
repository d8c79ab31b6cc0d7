// Laplace law, 2D, with the continuum surface force (cases/laplace_drop_csf.toml, docs/csf.md):
// a drop of radius R in vacuum has the interior pressure sigma/R. Without a pair force the EOS
// pressure is the whole pressure (no virial term), so the core's mean EOS pressure is the jump.
//
// The case's drop, R = 18 L0 at L0 = 25 um (its lattice and relaxation: velocities damped for
// 1 ms, then sampled every 20 steps until 1.4 ms): sigma = P_core R_area is held to the 5 % of
// the pair force's Laplace test (tests/capillary/test_laplace.cpp). CSF's sigma has an offset of
// order L0/R (docs/csf.md: +6.3 % at 12 L0, +3.9 % at 18 and 24 L0), so a series' slope is not
// the measure here; the smallest drop that meets 5 % is. Cost: 1020 particles, 1736 steps, ~3 s
// on one core.
#include "analysis/drop_analysis.hpp"
#include "scene/particle_builder.hpp"
#include "scene/scene_reader.hpp"
#include "solver/simulation.hpp"
#include "support/backends.hpp"
#include "support/case_files.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace capsph;

template <class ExecSpace>
class LaplaceCsfTest : public ::testing::Test {};
TYPED_TEST_SUITE(LaplaceCsfTest, capsph::testing::Backends, capsph::testing::BackendName);

TYPED_TEST(LaplaceCsfTest, PressureJumpIsSigmaOverR) {
  const double L0 = 2.5e-5, sigma = 0.073;
  const double radius_in_spacings = 18;
  const Scene scene = read_scene(capsph::testing::case_path("laplace_drop_csf.toml"),
                                 {"block.drop.radius=" + std::to_string(radius_in_spacings * L0)});
  // The force pulls the outer row onto the next: its kernel-weighted number density is 0.89 of
  // a full lattice's (about 0.6 with the pair force), so the interface is taken below 0.95
  // rather than the default 0.8 (analysis/drop_analysis.hpp).
  DropOptions options;
  options.interface_fraction = 0.95;
  Simulation<TypeParam> sim(scene, build_particles(scene));
  std::vector<DropMeasurement> samples;
  while (sim.time() < scene.end_time) {
    sim.limit_next_step(scene.end_time - sim.time());
    sim.step();
    if (sim.time() >= scene.relax_time && sim.steps() % 20 == 0)
      samples.push_back(measure_drop(sim.host_state(), scene, options));
  }
  ASSERT_FALSE(samples.empty());
  const DropMeasurement m = average(samples);
  const double measured = m.core_pressure * m.radius_area;
  std::printf(
      "CSF Laplace drop R = %.0f L0: R_area %.4e m, core %zu particles, rho %.2f, P_eos %.2f "
      "Pa (sigma/R %.2f), sigma = P R = %.5f N/m (%+.2f %%), circularity %.3f, "
      "mu|u|max/sigma %.2e, %zu samples, %ld steps\n",
      radius_in_spacings, m.radius_area, m.core_particles, m.core_density, m.core_pressure,
      sigma / m.radius_area, measured, 100 * (measured / sigma - 1), m.circularity,
      spurious_capillary_number(m, scene.materials.at(0).viscosity, sigma), samples.size(),
      sim.steps());
  // 5 %, the pair force's tolerance (measured +3.9 %).
  EXPECT_NEAR(measured, sigma, 0.05 * sigma);
  // Spurious currents at rest: a bound that fails only on a broken balance, the pair force's
  // (tests/capillary/test_laplace.cpp: mu |u|max / sigma < 2e-2).
  EXPECT_LT(spurious_capillary_number(m, scene.materials.at(0).viscosity, sigma), 2e-2);
}

}  // namespace
