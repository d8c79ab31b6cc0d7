// A liquid's pair strength given as a surface tension ([[pair_force.strength]] surface_tension
// with [pair_force] calibration_ratio) must produce the strength whose continuum surface tension
// times the ratio is the requested sigma, and for the cases' spline at the Laplace calibration
// ratio 1.027 the strength the drop cases use (3.72e-2 N/m, docs/capillary.md; 3 digits given).
#include "calibration/calibration_sigma.hpp"
#include "scene/pair_force.hpp"
#include "scene/scene_reader.hpp"
#include "support/case_files.hpp"

#include <gtest/gtest.h>

namespace {

using namespace capsph;

TEST(SurfaceTensionKey, StrengthFromCalibratedSigma) {
  const Scene explicit_s = read_scene(capsph::testing::case_path("laplace_drop.toml"), {});
  // The same scene asking for sigma = 0.073 N/m instead of giving s (an override cannot add a
  // key, so the scene text is edited).
  std::string text = explicit_s.text;
  const auto at = text.find(", s = ");
  ASSERT_NE(at, std::string::npos);
  const auto end = text.find_first_of("}\n", at);
  text.replace(at, end - at, ", surface_tension = 0.073 ");
  const Scene scene =
      parse_scene(text, "laplace_sigma.toml", {"pair_force.calibration_ratio=1.027"});
  const Real s = pair_force_of(scene)->strength[0];
  const Real explicit_strength = pair_force_of(explicit_s)->strength[0];
  EXPECT_NEAR(continuum_surface_tension(*pair_force_of(scene), scene.spacing, s) * 1.027, 0.073,
              1e-12);
  EXPECT_NEAR(s, explicit_strength, 0.005 * explicit_strength);
}

TEST(SurfaceTensionKey, OnlyForALiquidWithItself) {
  const std::string text = R"(
[domain]
min = [-1.0, -1.0]
max = [1.0, 1.0]
[discretisation]
spacing = 0.05
[time]
end = 0.1
[[material]]
name = "water"
density = 1000.0
sound_speed = 10.0
[[material]]
name = "glass"
density = 1000.0
sound_speed = 10.0
[[block]]
name = "drop"
material = "water"
min = [-0.2, -0.2]
max = [0.2, 0.2]
[pair_force]
shape = "spline"
range = 0.3
[[pair_force.strength]]
a = "water"
b = "glass"
surface_tension = 0.07
)";
  try {
    parse_scene(text, "pair.toml", {});
    FAIL() << "a surface tension between two materials was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("pair_force.strength[0].surface_tension"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
