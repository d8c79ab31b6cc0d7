// Sessile drops (cases/sessile_drop.toml, docs/method.md sections 3, 4, 7; docs/sessile.md): a drop
// laid on the wall as a 1.0 x 0.5 mm rectangle (initial angle 90) spreads or retracts to the
// static angle its liquid-solid strength s_ls gives. The strengths are the calibrated ones of
// docs/sessile.md for the case's extrapolated wall ("Calibration", advancing branch, measured
// with measure_contact_angle): s_ls/s_ll = 0.2337 -> 120 degrees, 0.6717 -> 65, 0.7643 -> 45.
// Near 45 the advancing branch is steep (about 190 degrees per unit of the ratio), so the
// 45-degree case holds its 3 degrees only because the runs are deterministic.
// calibrate_contact_angle() runs them, each until the angle changes by less than 0.5 degrees
// over 3 ms (20 ms at most), and measures the angle with
// measure_contact_angle on both contact lines (and the cap formula tan(theta/2) = 2H/L).
//
// Resolution: the case's, L0 = 50 um (200 liquid and 576 solid particles); ~620 steps per ms,
// ~1.1 s per simulated ms on one core, 6-8 ms per run (~25 s for the three on one core).
//
// The calibration file: write/read round trip, the inversion, and a corpus of malformed files
// (tests/capillary/bad_calibration/: each names the key its error must name in its first line,
// "# expect: KEY"; "# request: DEGREES" asks a valid file for an angle).
#include "calibration/calibration_theta.hpp"
#include "scene/pair_force.hpp"
#include "calibration/scene_calibration.hpp"
#include "scene/scene_description.hpp"
#include "scene/scene_reader.hpp"
#include "support/backends.hpp"
#include "support/case_files.hpp"
#include "support/temp_dir.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace {

using namespace capsph;

template <class ExecSpace>
class SessileTest : public ::testing::Test {};
TYPED_TEST_SUITE(SessileTest, capsph::testing::Backends, capsph::testing::BackendName);

TYPED_TEST(SessileTest, ReachesTheCalibratedAngle) {
  const Scene scene = read_scene(capsph::testing::case_path("sessile_drop.toml"), {});
  const double L0 = scene.spacing, sigma = 0.073, mu = scene.materials.at(0).viscosity;
  ThetaCalibrationSettings settings;
  settings.ratios = {0.2337, 0.6717, 0.7643};
  const ThetaCalibration cal = calibrate_contact_angle<TypeParam>(scene, settings);
  ASSERT_EQ(cal.runs.size(), 3u);

  const double targets[] = {120.0, 65.0, 45.0};
  for (std::size_t k = 0; k < 3; ++k) {
    const SessileRun& r = cal.runs[k];
    std::printf(
        "sessile s_ls/s_ll %.3f (target %.0f): left %.2f right %.2f (std %.2f/%.2f), mean %.2f, "
        "cap %.2f; %s after %.1f ms, %ld steps, %.1f s; min gap to the top solid row %.2f L0, "
        "nearest solid %.2f L0; mu|u|max/sigma %.2e\n",
        r.ratio, targets[k], r.final_angle.left, r.final_angle.right, r.left_std, r.right_std,
        r.final_angle.fitted, r.final_angle.cap, r.steady ? "steady" : "NOT steady", 1e3 * r.time,
        r.steps, r.wall_seconds, r.min_gap / L0, r.min_solid_distance / L0,
        mu * r.max_speed / sigma);
    ASSERT_TRUE(r.final_angle.valid);
    EXPECT_TRUE(r.steady);
    // The bound: within 3 degrees of the requested angle, on both contact lines.
    EXPECT_NEAR(r.final_angle.left, targets[k], 3.0);
    EXPECT_NEAR(r.final_angle.right, targets[k], 3.0);
    // The cap formula agrees with the contact-line fit (a cross-check of the measurement) down
    // to 65 degrees (measured 1.5 and 1.2 degrees apart). At 45 the drop is no circular cap:
    // the contact region spreads in a foot below the cap, and 2 atan(2H/L) reads 4 degrees
    // more than the contact-line fit (49.1 against 45.1; docs/sessile.md).
    if (targets[k] > 50) {
      EXPECT_NEAR(r.final_angle.cap, r.final_angle.fitted, 3.0);
    }
    // No fluid particle ever entered the wall: none came closer than L0/2 to a surface solid
    // over every step (docs/walls.md: the spreading edge of a wetting drop settles in the
    // hollows between two surface solids, 0.71 L0 from each).
    EXPECT_GT(r.min_gap, 0.0);
    EXPECT_GE(r.min_solid_distance, 0.5 * L0);
    // Spurious currents at rest: a bound that fails only on a broken balance.
    EXPECT_LT(mu * r.max_speed / sigma, 2e-2);
  }
  // The relation inverts: the strength for 90 degrees lies between the two points.
  const double r90 = ratio_for_contact_angle(cal, 90.0);
  EXPECT_GT(r90, 0.2337);
  EXPECT_LT(r90, 0.6717);
}

// A calibration table as the command writes it.
ThetaCalibration synthetic_calibration() {
  ThetaCalibration c;
  c.branch = ThetaBranch::advancing;
  c.liquid_strength = 3.72e-2;
  c.ratios = {0.25, 0.5, 0.8, 0.95};
  c.advancing = {120.4, 92.8, 64.3, 45.0};
  c.advancing_cap = {120.0, 93.0, 64.0, 45.5};
  c.receding = {120.9, 88.1, 48.6, 27.0};
  c.receding_cap = {121.0, 88.0, 49.0, 27.5};
  c.fit = fit_theta(ThetaBranch::advancing, c.ratios, c.advancing);
  c.other = fit_theta(ThetaBranch::receding, c.ratios, c.receding);
  return c;
}

TEST(ThetaCalibrationFile, RoundTripAndInversion) {
  const capsph::testing::TempDir dir("capsph_theta");
  const ThetaCalibration c = synthetic_calibration();
  const std::string file = (dir.path() / "theta.toml").string();
  std::ofstream(file) << theta_calibration_toml(c, "scene text\nratios = 0.25 0.5\n", "serial");
  const ThetaCalibration r = read_theta_calibration(file);
  EXPECT_EQ(r.file, file);
  EXPECT_EQ(r.branch, ThetaBranch::advancing);
  ASSERT_EQ(r.ratios.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(r.ratios[k], c.ratios[k]);
    EXPECT_DOUBLE_EQ(r.advancing[k], c.advancing[k]);
    EXPECT_DOUBLE_EQ(r.receding[k], c.receding[k]);
  }
  EXPECT_NEAR(r.fit.slope, c.fit.slope, 1e-12);
  EXPECT_NEAR(r.fit.rms_residual, c.fit.rms_residual, 1e-12);
  // At a measured point the inversion returns its ratio; between points it interpolates
  // linearly in cos theta.
  EXPECT_NEAR(ratio_for_contact_angle(r, 64.3), 0.8, 1e-12);
  const double c65 = std::cos(65 * M_PI / 180), c1 = std::cos(92.8 * M_PI / 180),
               c2 = std::cos(64.3 * M_PI / 180);
  EXPECT_NEAR(ratio_for_contact_angle(r, 65.0), 0.5 + 0.3 * (c65 - c1) / (c2 - c1), 1e-12);
  EXPECT_NEAR(strength_for_contact_angle(r, 120.4, 3.0e-2), 0.25 * 3.0e-2, 1e-14);
  EXPECT_NEAR(ratio_for_contact_angle(r, 48.6, ThetaBranch::receding), 0.8, 1e-12);
  // The least-squares line reproduces the points to its residual.
  EXPECT_LT(c.fit.rms_residual, 0.1);
  EXPECT_GT(c.fit.slope, 0);
}

// A scene asks for an angle instead of a strength: [[pair_force.strength]] with contact_angle and
// calibration gets s_ls = s_ll x the calibration's ratio for that angle, exactly as
// strength_for_contact_angle gives it; an angle outside the calibrated range is refused with
// the scene's file, line and key.
TEST(ThetaCalibrationFile, SceneAsksForAnAngle) {
  const capsph::testing::TempDir dir("capsph_theta_scene");
  const ThetaCalibration c = synthetic_calibration();
  const std::filesystem::path file = dir.path() / "theta.toml";
  std::ofstream(file) << theta_calibration_toml(c, "inputs\n", "serial");
  std::string text = capsph::testing::read_text(capsph::testing::case_path("sessile_drop.toml"));
  const std::string old_entry = "{ a = \"liquid\", b = \"solid\", s = 2.511e-2 }";
  const auto at = text.find(old_entry);
  ASSERT_NE(at, std::string::npos);
  auto scene_for = [&](const std::string& degrees) {
    std::string t = text;
    t.replace(at, old_entry.size(),
              "{ a = \"liquid\", b = \"solid\", contact_angle = " + degrees +
                  ", calibration = \"theta.toml\" }");
    Scene scene = parse_scene(t, (dir.path() / "sessile.toml").string());
    apply_scene_calibrations(scene);
    return scene;
  };
  const Scene scene = scene_for("65.0");
  const std::vector<Real>& strength = pair_force_of(scene)->strength;
  const double s_ll = strength[0];
  EXPECT_EQ(s_ll, 3.72e-2);
  EXPECT_EQ(strength[1], strength_for_contact_angle(c, 65.0, s_ll));
  EXPECT_EQ(strength[2], strength[1]);
  try {
    scene_for("150.0");  // the table spans 45-120.4 degrees
    FAIL() << "an angle outside the calibration was accepted";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("sessile.toml"), std::string::npos) << what;
    EXPECT_NE(what.find("contact_angle"), std::string::npos) << what;
  }
}

// Reading a scene reads no calibration (calibration/scene_calibration.hpp): the reader leaves
// the angle's strength pending (NaN, which describe_scene refuses to record) even when the
// file does not exist; the calibration step then fails at the scene's `calibration` key.
TEST(ThetaCalibrationFile, ReadingASceneReadsNoCalibration) {
  std::string text = capsph::testing::read_text(capsph::testing::case_path("sessile_drop.toml"));
  const std::string old_entry = "{ a = \"liquid\", b = \"solid\", s = 2.511e-2 }";
  const auto at = text.find(old_entry);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, old_entry.size(),
               "{ a = \"liquid\", b = \"solid\", contact_angle = 65.0, "
               "calibration = \"no_such_calibration.toml\" }");
  Scene scene = parse_scene(text, "sessile.toml");
  ASSERT_EQ(pair_force_of(scene)->uncalibrated.size(), 1u);
  EXPECT_TRUE(std::isnan(pair_force_of(scene)->strength[1]));
  EXPECT_THROW(describe_scene(scene), std::logic_error);
  try {
    apply_scene_calibrations(scene);
    FAIL() << "a missing calibration file was accepted";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("sessile.toml:"), std::string::npos) << what;
    EXPECT_NE(what.find("pair_force.strength[1].calibration"), std::string::npos) << what;
    EXPECT_NE(what.find("no_such_calibration.toml"), std::string::npos) << what;
  }
}

// Each file of the corpus names, in its first lines, the key its error must name
// ("# expect: KEY") and optionally an angle to ask a valid file for ("# request: DEGREES").
TEST(ThetaCalibrationFile, MalformedFilesNameTheFileAndKey) {
  const std::filesystem::path corpus =
      capsph::testing::repository_path("tests/capillary/bad_calibration");
  int files = 0;
  for (const std::string& name : capsph::testing::directory_entries(corpus)) {
    const std::filesystem::path path = corpus / name;
    const std::string text = capsph::testing::read_text(path);
    auto header = [&](const std::string& tag) {
      const auto at = text.find("# " + tag + ": ");
      if (at == std::string::npos) return std::string();
      const auto begin = at + tag.size() + 4;
      return text.substr(begin, text.find('\n', begin) - begin);
    };
    const std::string key = header("expect"), request = header("request");
    ASSERT_FALSE(key.empty()) << name << " has no '# expect: KEY' line";
    ++files;
    std::string message;
    try {
      const ThetaCalibration cal = read_theta_calibration(path.string());
      if (!request.empty()) strength_for_contact_angle(cal, std::stod(request), 3.72e-2);
    } catch (const std::invalid_argument& e) {
      message = e.what();
    }
    std::printf("%s:\n  %s\n", name.c_str(), message.c_str());
    ASSERT_FALSE(message.empty()) << name << " was accepted";
    EXPECT_NE(message.find(path.string()), std::string::npos) << name << ": " << message;
    EXPECT_NE(message.find(key), std::string::npos) << name << ": " << message;
  }
  EXPECT_GE(files, 8);
}

}  // namespace
