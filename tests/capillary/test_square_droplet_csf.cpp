// The square droplet with the continuum surface force (cases/square_droplet_csf.toml,
// docs/csf.md): a 1 mm square of liquid in vacuum relaxes to a circle of radius
// L/sqrt(pi) = 0.5642 mm without its particles flying apart.
//
// Resolution: L0 = 50 um (400 particles), as the pair force's test
// (tests/capillary/test_square_droplet.cpp), whose bounds this one holds; ~1 s on one core.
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
class SquareDropletCsfTest : public ::testing::Test {};
TYPED_TEST_SUITE(SquareDropletCsfTest, capsph::testing::Backends, capsph::testing::BackendName);

TYPED_TEST(SquareDropletCsfTest, RelaxesToCircleOfEqualArea) {
  const Scene scene = read_scene(capsph::testing::case_path("square_droplet_csf.toml"),
                                 {"discretisation.spacing=5e-5"});
  const double L = 1e-3, R = L / std::sqrt(3.14159265358979323846), L0 = scene.spacing;
  // The force pulls the outer row onto the next: its kernel-weighted number density is 0.89 of
  // a full lattice's (about 0.6 with the pair force), so the interface is taken below 0.95
  // rather than the default 0.8 (analysis/drop_analysis.hpp).
  DropOptions options;
  options.interface_fraction = 0.95;
  Simulation<TypeParam> sim(scene, build_particles(scene));
  const DropMeasurement start = measure_drop(sim.host_state(), scene, options);
  // Capillary time sqrt(rho R^3/sigma) = 1.6 ms, viscous time mu R/sigma = 0.8 ms: 3 ms of
  // relaxation, then the mean of 0.5 ms of samples.
  std::vector<DropMeasurement> samples;
  double farthest = 0;
  while (sim.time() < 3.5e-3) {
    sim.step();
    if (sim.time() > 3e-3 && sim.steps() % 20 == 0) {
      samples.push_back(measure_drop(sim.host_state(), scene, options));
      farthest = std::fmax(farthest, samples.back().radius_max);
    }
  }
  ASSERT_FALSE(samples.empty());
  const DropMeasurement m = average(samples);
  const double r_shape = 0.5 * (m.radius_min + m.radius_max) + 0.5 * L0;
  std::printf(
      "CSF square droplet: circularity %.3f -> %.3f, mode 4 %.4f -> %.4f, R_area %.4e m (%+.2f "
      "%% of L/sqrt(pi)), R(theta) + L0/2 %.4e m (%+.2f %%), farthest particle %.3f R, "
      "mu|u|max/sigma %.2e, %ld steps\n",
      start.circularity, m.circularity, start.modes[4], m.modes[4], m.radius_area,
      100 * (m.radius_area / R - 1), r_shape, 100 * (r_shape / R - 1), farthest / R,
      spurious_capillary_number(m, scene.materials.at(0).viscosity, 0.073), sim.steps());
  // The start is the square (0.72 with 36 bins).
  EXPECT_LT(start.circularity, 0.75);
  // The pair-force test's bounds: the area radius within 2 % of L/sqrt(pi), the outline within
  // half a spacing, min/max of R(theta) above 0.95 and the corner mode (0.08 at the start)
  // below 0.01. Measured: -0.06 %, -3.2 % (0.36 L0), 0.966, 0.005.
  EXPECT_NEAR(m.radius_area, R, 0.02 * R);
  EXPECT_NEAR(r_shape, R, 0.5 * L0);
  EXPECT_GT(m.circularity, 0.95);
  EXPECT_LT(m.modes[4], 0.01);
  // Nothing flies apart: no particle farther from the centre than the edge plus a spacing
  // (measured 0.94 R: the outermost centres sit inside the edge).
  EXPECT_LT(farthest, R + L0);
}

}  // namespace
