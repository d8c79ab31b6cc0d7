// The paper's square droplet (cases/square_droplet.toml, docs/method.md section 6): a 1 mm square
// of liquid in vacuum relaxes to a circle of radius L/sqrt(pi) = 0.5642 mm.
//
// Resolution: L0 = 50 um (400 particles, the pair-force range scaled with it to 6 L0, strength
// unchanged since sigma ~ s (h_p/L0)^4 at fixed h_p/L0), half the case's: the shape mode that
// turns the square into a circle is resolved by R = 11 L0, and the run takes ~3 s on one core.
// At the case's L0 = 25 um the drop is circular to 0.95 at 1 ms and 0.97 at 5 ms
// (docs/capillary.md).
#include "capillary/square_droplet_relaxation.hpp"
#include "scene/scene_reader.hpp"
#include "support/backends.hpp"
#include "support/case_files.hpp"

#include <cstdio>

namespace {

using namespace capsph;
using capsph::testing::outline_radius;

template <class ExecSpace>
class SquareDropletTest : public ::testing::Test {};
TYPED_TEST_SUITE(SquareDropletTest, capsph::testing::Backends, capsph::testing::BackendName);

TYPED_TEST(SquareDropletTest, RelaxesToCircleOfEqualArea) {
  const Scene scene = read_scene(capsph::testing::case_path("square_droplet.toml"),
                                 {"discretisation.spacing=5e-5", "pair_force.range=3e-4"});
  const double R = capsph::testing::square_droplet_radius(), L0 = scene.spacing;
  const double sigma = 0.073, mu = scene.materials.at(0).viscosity;
  const auto r = capsph::testing::relax_square_droplet<TypeParam>(scene);
  const DropMeasurement &start = r.start, &m = r.mean;
  const double r_shape = outline_radius(m, L0);
  std::printf(
      "square droplet: circularity %.3f -> %.3f, mode 4 %.4f -> %.4f, R_area %.4e m (%+.2f %% "
      "of L/sqrt(pi)), R(theta) + L0/2 %.4e m (%+.2f %%), circle fit to %zu interface "
      "particles %.4e m, core density %.2f, mu|u|max/sigma %.2e, %ld steps\n",
      start.circularity, m.circularity, start.modes[4], m.modes[4], m.radius_area,
      100 * (m.radius_area / R - 1), r_shape, 100 * (r_shape / R - 1), m.interface_particles,
      m.interface_circle.radius, m.core_density, spurious_capillary_number(m, mu, sigma), r.steps);
  // The shared bounds (square_droplet_relaxation.hpp). Measured: the area radius -0.8 % (the
  // cohesion compresses the drop by 1.6 %, which shrinks R by 0.8 %), R(theta) + L0/2 -1.6 %,
  // min/max of R(theta) 0.98 (the frozen square of the unclamped cosine: 0.76), corner mode
  // 0.004.
  capsph::testing::expect_relaxed_to_circle(r, L0);
  // The circle fit to the interface particles + L0/2 within half a spacing too (measured
  // -1.9 %).
  EXPECT_NEAR(m.interface_circle.radius + 0.5 * L0, R, 0.5 * L0);
}

}  // namespace
