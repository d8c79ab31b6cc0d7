// The square droplet with the continuum surface force (cases/square_droplet_csf.toml,
// docs/csf.md): a 1 mm square of liquid in vacuum relaxes to a circle of radius
// L/sqrt(pi) = 0.5642 mm without its particles flying apart.
//
// Resolution: L0 = 50 um (400 particles), as the pair force's test
// (tests/capillary/test_square_droplet.cpp), whose bounds this one holds; ~1 s on one core.
#include "capillary/square_droplet_relaxation.hpp"
#include "scene/scene_reader.hpp"
#include "support/backends.hpp"
#include "support/case_files.hpp"

#include <cstdio>

namespace {

using namespace capsph;

template <class ExecSpace>
class SquareDropletCsfTest : public ::testing::Test {};
TYPED_TEST_SUITE(SquareDropletCsfTest, capsph::testing::Backends, capsph::testing::BackendName);

TYPED_TEST(SquareDropletCsfTest, RelaxesToCircleOfEqualArea) {
  const Scene scene = read_scene(capsph::testing::case_path("square_droplet_csf.toml"),
                                 {"discretisation.spacing=5e-5"});
  const double R = capsph::testing::square_droplet_radius(), L0 = scene.spacing;
  // The force pulls the outer row onto the next: its kernel-weighted number density is 0.89 of
  // a full lattice's (about 0.6 with the pair force), so the interface is taken below 0.95
  // rather than the default 0.8 (analysis/drop_analysis.hpp).
  DropOptions options;
  options.interface_fraction = 0.95;
  const auto r = capsph::testing::relax_square_droplet<TypeParam>(scene, options);
  const DropMeasurement &start = r.start, &m = r.mean;
  const double r_shape = capsph::testing::outline_radius(m, L0);
  std::printf(
      "CSF square droplet: circularity %.3f -> %.3f, mode 4 %.4f -> %.4f, R_area %.4e m (%+.2f "
      "%% of L/sqrt(pi)), R(theta) + L0/2 %.4e m (%+.2f %%), farthest particle %.3f R, "
      "mu|u|max/sigma %.2e, %ld steps\n",
      start.circularity, m.circularity, start.modes[4], m.modes[4], m.radius_area,
      100 * (m.radius_area / R - 1), r_shape, 100 * (r_shape / R - 1), r.farthest / R,
      spurious_capillary_number(m, scene.materials.at(0).viscosity, 0.073), r.steps);
  // The pair-force test's bounds (square_droplet_relaxation.hpp). Measured: the area radius
  // -0.06 %, R(theta) + L0/2 -3.2 % (0.36 L0), min/max of R(theta) 0.966, corner mode 0.005.
  capsph::testing::expect_relaxed_to_circle(r, L0);
  // Nothing flies apart: no particle farther from the centre than the edge plus a spacing
  // (measured 0.94 R: the outermost centres sit inside the edge).
  EXPECT_LT(r.farthest, R + L0);
}

}  // namespace
