// The paper's square droplet (cases/square_droplet.toml, docs/method.md section 6): a 1 mm square
// of liquid in vacuum relaxes to a circle of radius L/sqrt(pi) = 0.5642 mm.
//
// Resolution: L0 = 50 um (400 particles, the pair-force range scaled with it to 6 L0, strength
// unchanged since sigma ~ s (h_p/L0)^4 at fixed h_p/L0), half the case's: the shape mode that
// turns the square into a circle is resolved by R = 11 L0, and the run takes ~3 s on one core.
// At the case's L0 = 25 um the drop is circular to 0.95 at 1 ms and 0.97 at 5 ms
// (docs/capillary.md).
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
class SquareDropletTest : public ::testing::Test {};
TYPED_TEST_SUITE(SquareDropletTest, capsph::testing::Backends, capsph::testing::BackendName);

TYPED_TEST(SquareDropletTest, RelaxesToCircleOfEqualArea) {
  const Scene scene = read_scene(capsph::testing::case_path("square_droplet.toml"),
                                 {"discretisation.spacing=5e-5", "pair_force.range=3e-4"});
  const double L = 1e-3, R = L / std::sqrt(3.14159265358979323846), L0 = scene.spacing;
  const double sigma = 0.073, mu = scene.materials.at(0).viscosity;
  Simulation<TypeParam> sim(scene, build_particles(scene));
  const DropMeasurement start = measure_drop(sim.host_state(), scene);
  // Capillary time sqrt(rho R^3/sigma) = 1.6 ms, viscous time mu R/sigma = 0.8 ms: 3 ms of
  // relaxation, then the mean of 0.5 ms of samples (the shape still rings by ~0.5 %).
  std::vector<DropMeasurement> samples;
  while (sim.time() < 3.5e-3) {
    sim.step();
    if (sim.time() > 3e-3 && sim.steps() % 20 == 0)
      samples.push_back(measure_drop(sim.host_state(), scene));
  }
  ASSERT_FALSE(samples.empty());
  const DropMeasurement m = average(samples);
  // The outermost particle centres of a bin sit ~L0/2 inside the drop's edge.
  const double r_shape = 0.5 * (m.radius_min + m.radius_max) + 0.5 * L0;
  std::printf(
      "square droplet: circularity %.3f -> %.3f, mode 4 %.4f -> %.4f, R_area %.4e m (%+.2f %% "
      "of L/sqrt(pi)), R(theta) + L0/2 %.4e m (%+.2f %%), circle fit to %zu interface "
      "particles %.4e m, core density %.2f, mu|u|max/sigma %.2e, %ld steps\n",
      start.circularity, m.circularity, start.modes[4], m.modes[4], m.radius_area,
      100 * (m.radius_area / R - 1), r_shape, 100 * (r_shape / R - 1), m.interface_particles,
      m.interface_circle.radius, m.core_density, spurious_capillary_number(m, mu, sigma),
      sim.steps());
  // The start is the square: R(theta) from L/2 to L/sqrt(2), 0.72 with 36 bins.
  EXPECT_LT(start.circularity, 0.75);
  // The tolerance: the radius within 2 % of L/sqrt(pi). From the area, the mass over
  // the core density (compressed by the cohesion, 1.6 %, which shrinks R by 0.8 %; measured
  // -0.8 %).
  EXPECT_NEAR(m.radius_area, R, 0.02 * R);
  // From the outline, which the particles quantise: the outermost centres lie 0.5-0.7 L0
  // inside the edge, so R(theta) + L0/2 and the circle fit + L0/2 are held to half a spacing,
  // 4.4 % of R at this resolution (measured -1.6 % and -1.9 %).
  EXPECT_NEAR(r_shape, R, 0.5 * L0);
  EXPECT_NEAR(m.interface_circle.radius + 0.5 * L0, R, 0.5 * L0);
  // Circular: the relaxed surface is a smooth ring of particles, min/max of R(theta) 0.98
  // (a lattice disc of 11 L0 scores 0.92-0.95, the frozen square of the unclamped cosine
  // 0.76), and the square's corner mode, 0.075 at the start, is gone (measured 0.004; 0.01 is
  // a quarter of a spacing of corner left).
  EXPECT_GT(m.circularity, 0.95);
  EXPECT_LT(m.modes[4], 0.01);
}

}  // namespace
