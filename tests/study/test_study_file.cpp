// The study file (study/study_file.hpp, docs/study.md): a complete file is read with its
// defaults, the scene path is resolved against the study file's directory, and every error
// names the file, the line and the dotted key, and says what was expected.
#include "scene/scene_reader.hpp"
#include "study/study_file.hpp"
#include "study/study_plan.hpp"
#include "support/case_files.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>

namespace {

using capsph::read_study_file;
using capsph::StudyConfig;

const std::string valid = R"([study]
name = "tube_test"
scene = "../cases/tube.toml"
probes = ["left", "right"]
viscosity = 0.1
surface_tension = 0.073
relax = 0.01
speeds = [2e-2, 6e-3, 2e-3]
travel = 2e-4
window = 0.004
directions = ["advancing", "receding"]
interfacial = [true, false]
)";

std::string write(const capsph::testing::TempDir& dir, const std::string& text) {
  const std::string path = (dir.path() / "study.toml").string();
  std::ofstream(path) << text;
  return path;
}

// The message of the SceneError reading `text` throws.
std::string error_of(const std::string& text, std::string* path = nullptr) {
  capsph::testing::TempDir dir;
  const std::string file = write(dir, text);
  if (path) *path = file;
  try {
    read_study_file(file);
  } catch (const capsph::SceneError& e) {
    return e.what();
  }
  return "no error";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

TEST(StudyFile, ValidFileWithDefaults) {
  capsph::testing::TempDir dir;
  const std::string file = write(dir, valid + "[study.quasi_static]\nspeed = 2e-4\nhold = 0.01\n");
  const StudyConfig c = read_study_file(file);
  EXPECT_EQ(c.name, "tube_test");
  EXPECT_EQ(c.scene, (dir.path().parent_path() / "cases/tube.toml").lexically_normal().string());
  EXPECT_EQ(c.jobs, 0);
  EXPECT_EQ(c.threads, 1);
  EXPECT_EQ(c.motion, 0);
  EXPECT_EQ(c.probes, (std::vector<std::string>{"left", "right"}));
  EXPECT_EQ(c.speeds, (std::vector<double>{2e-2, 6e-3, 2e-3}));
  ASSERT_EQ(c.directions.size(), 2u);
  EXPECT_EQ(c.directions[1], capsph::StudyDirection::receding);
  EXPECT_EQ(c.interfacial, (std::vector<bool>{true, false}));
  EXPECT_EQ(c.ramp, 0.0);
  EXPECT_TRUE(c.quasi_static.enabled);
  EXPECT_EQ(c.quasi_static.hold, 0.01);
  EXPECT_EQ(c.quasi_static.speed, 2e-4);
  EXPECT_EQ(c.travel, 2e-4);
  EXPECT_EQ(c.speed_travel, 2e-4);  // the speed runs move `travel` unless told
  EXPECT_FALSE(c.quasi_static.one_rest_branch);
  EXPECT_EQ(c.window, 0.004);
  EXPECT_TRUE(c.slip_probe.empty());
  EXPECT_TRUE(c.set.empty());
  EXPECT_EQ(c.steady_tolerance, 2.0);
}

TEST(StudyFile, MissingKey) {
  std::string path;
  const std::string e = error_of(replace(valid, "travel = 2e-4\n", ""), &path);
  EXPECT_EQ(
      e,
      path +
          ":1: key 'study.travel': missing required key in [study]; expected a positive number (m)")
      << e;
}

TEST(StudyFile, WrongType) {
  std::string path;
  const std::string e = error_of(replace(valid, "viscosity = 0.1", "viscosity = \"thick\""), &path);
  EXPECT_NE(e.find(path + ":5: key 'study.viscosity': expected a positive number"),
            std::string::npos)
      << e;
  const std::string b = error_of(replace(valid, "[true, false]", "[true, 1]"), &path);
  EXPECT_NE(b.find(path + ":12: key 'study.interfacial[1]': expected true or false"),
            std::string::npos)
      << b;
}

TEST(StudyFile, NegativeSpeed) {
  std::string path;
  const std::string e = error_of(replace(valid, "6e-3", "-6e-3"), &path);
  EXPECT_NE(
      e.find(path + ":8: key 'study.speeds[1]': expected a positive number (m/s), got -0.006"),
      std::string::npos)
      << e;
}

TEST(StudyFile, UnknownDirection) {
  std::string path;
  const std::string e = error_of(replace(valid, "\"receding\"", "\"sideways\""), &path);
  EXPECT_NE(e.find(path + ":11: key 'study.directions': expected an array of distinct strings, "
                          "each \"advancing\" or \"receding\", but element 1 is"),
            std::string::npos)
      << e;
}

TEST(StudyFile, UnknownKeyAndBadTables) {
  std::string path;
  const std::string e = error_of(replace(valid, "travel =", "travle = 1\ntravel ="), &path);
  EXPECT_NE(e.find(path + ":9: key 'study.travle': unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'travel'?"), std::string::npos) << e;
  const std::string w = error_of(valid + "[study.steady]\nwindow = 0.5\n", &path);
  EXPECT_NE(w.find(path + ":14: key 'study.steady.window': moved: [study] window = SECONDS"),
            std::string::npos)
      << w;
  // The protocol of docs/study.md: no cap on a run's length, the quasi-static travel is the
  // study's.
  const std::string cap =
      error_of(replace(valid, "window =", "max_move_time = 0.01\nwindow ="), &path);
  EXPECT_NE(cap.find(path + ":10: key 'study.max_move_time': removed: every run moves"),
            std::string::npos)
      << cap;
  const std::string qs =
      error_of(valid + "[study.quasi_static]\nspeed = 2e-4\ntravel = 2e-5\nhold = 0.01\n", &path);
  EXPECT_NE(qs.find(path + ":15: key 'study.quasi_static.travel': removed"), std::string::npos)
      << qs;
  // The speed runs move at least `travel`; the rest branches are "each" or "one".
  const std::string short_travel =
      error_of(replace(valid, "window =", "speed_travel = 1e-4\nwindow ="), &path);
  EXPECT_NE(short_travel.find(path + ":10: key 'study.speed_travel': expected at least `travel`"),
            std::string::npos)
      << short_travel;
  const std::string branches = error_of(
      valid + "[study.quasi_static]\nspeed = 2e-4\nhold = 0.01\nrest_branches = \"two\"\n", &path);
  EXPECT_NE(branches.find(path + ":16: key 'study.quasi_static.rest_branches'"), std::string::npos)
      << branches;
  EXPECT_NE(branches.find("\"each\""), std::string::npos) << branches;
  const std::string set =
      error_of(replace(valid, "window =", "set = [\"time.safety\"]\nwindow ="), &path);
  EXPECT_NE(set.find(path + ":10: key 'study.set[0]': expected a \"key=value\" override"),
            std::string::npos)
      << set;
  const std::string none = error_of("[scene]\nname = \"x\"\n", &path);
  EXPECT_NE(none.find(path), std::string::npos) << none;
  EXPECT_NE(none.find("scene"), std::string::npos) << none;
  const std::string syntax = error_of("[study\n", &path);
  EXPECT_EQ(syntax.rfind(path + ": TOML syntax", 0), 0u) << syntax;
}

// The start of a study of the smoke scene (L0 = 50 um): relaxed for 4 ms, a 0.5 ms ramp.
std::string smoke_study_start() {
  return R"([study]
scene = ")" +
         capsph::testing::repository_path("tests/study/smoke_scene.toml") + R"("
probes = ["left", "right"]
viscosity = 0.1
surface_tension = 0.073
relax = 0.004
ramp = 5e-4
)";
}

}  // namespace

// The theta_d window of a moving run is whole stick-slip periods L0 / v (study/study_plan.hpp):
// the fewest, at least 2, as long as `window`, that fit the constant-speed part. The scene's
// L0 = 50 um; travel 0.2 mm (4 L0), ramp 0.5 ms, window 4 ms.
TEST(StudyFile, ThetaDWindowsAreWholeLatticePeriods) {
  capsph::testing::TempDir dir;
  const std::string path = write(dir, smoke_study_start() + R"(speeds = [3e-2, 9.49e-3, 3e-3]
travel = 2e-4
window = 0.004
directions = ["advancing"]
interfacial = [true]

[study.quasi_static]
speed = 3e-4
hold = 0.004
)");
  const std::vector<capsph::StudyRun> runs = capsph::plan_study(read_study_file(path));
  std::map<std::string, const capsph::StudyRun*> by_name;
  for (const auto& r : runs) by_name[r.name] = &r;
  // 30 mm/s: P = 1.67 ms, 3 periods = 5 ms >= 4 ms, inside the 6.42 ms at full speed.
  EXPECT_NEAR(by_name.at("advancing_eta_v0.03")->lattice_period, 5e-5 / 3e-2, 1e-15);
  EXPECT_EQ(by_name.at("advancing_eta_v0.03")->window_periods, 3);
  // 9.49 and 3 mm/s: a period is longer than 4 ms, so the minimum of 2 (10.5 and 33 ms).
  EXPECT_EQ(by_name.at("advancing_eta_v0.00949")->window_periods, 2);
  EXPECT_EQ(by_name.at("advancing_eta_v0.003")->window_periods, 2);
  // 0.3 mm/s: 2 periods of 0.167 s inside the 0.67 s of its move.
  EXPECT_EQ(by_name.at("advancing_eta_quasi_static")->window_periods, 2);
  EXPECT_NEAR(by_name.at("advancing_eta_quasi_static")->lattice_period, 5e-5 / 3e-4, 1e-15);
  // The rest branch does not move: the plain window.
  EXPECT_EQ(by_name.at("rest_eta")->lattice_period, 0.0);
  EXPECT_EQ(by_name.at("rest_eta")->window_periods, 0);
}

// speed_travel moves the speed runs further than `travel` and leaves the quasi-static runs and the
// rest branch at `travel`; rest_branches = "one" plans a single rest branch, with the first
// interfacial setting, for every setting (docs/study.md). The scene's L0 = 50 um, ramp 0.5 ms.
TEST(StudyFile, SpeedRunsTravelFurtherAndOneRestBranchServesAll) {
  capsph::testing::TempDir dir;
  const std::string path = write(dir, smoke_study_start() + R"(speeds = [3e-2, 3e-3]
travel = 2e-4
speed_travel = 6e-4
window = 0.004
directions = ["advancing", "receding"]
interfacial = [true, false]

[study.quasi_static]
speed = 3e-4
hold = 0.004
rest_branches = "one"
)");
  const std::vector<capsph::StudyRun> runs = capsph::plan_study(read_study_file(path));
  std::map<std::string, const capsph::StudyRun*> by_name;
  int rest_branches = 0;
  for (const auto& r : runs) {
    by_name[r.name] = &r;
    rest_branches += r.rest ? 1 : 0;
  }
  // T = travel / speed + ramp / 2 after the relaxation (docs/study.md, Runs).
  EXPECT_NEAR(by_name.at("receding_noeta_v0.03")->motion_stop, 0.004 + 6e-4 / 3e-2 + 2.5e-4, 1e-15);
  EXPECT_NEAR(by_name.at("advancing_eta_v0.003")->motion_stop, 0.004 + 6e-4 / 3e-3 + 2.5e-4, 1e-15);
  const double quasi_static_stop = 0.004 + 2e-4 / 3e-4 + 2.5e-4;
  EXPECT_NEAR(by_name.at("advancing_eta_quasi_static")->motion_stop, quasi_static_stop, 1e-15);
  EXPECT_NEAR(by_name.at("receding_noeta_quasi_static")->end, quasi_static_stop + 0.004, 1e-15);
  // 30 mm/s: 12 periods of 1.67 ms fit the 20 ms at full speed; 3 are the fewest as long as 4 ms.
  EXPECT_EQ(by_name.at("receding_noeta_v0.03")->window_periods, 3);
  // One rest branch, with the interfacial force (the first setting), as long as a quasi-static run.
  ASSERT_EQ(rest_branches, 1);
  ASSERT_EQ(by_name.count("rest_eta"), 1u);
  EXPECT_TRUE(by_name.at("rest_eta")->interfacial);
  EXPECT_NEAR(by_name.at("rest_eta")->end, quasi_static_stop + 0.004, 1e-15);
  EXPECT_EQ(by_name.count("rest_noeta"), 0u);
}

// The halves test (SteadyTest::halves) makes a speed run's window its two halves of half_travel
// lattice spacings each when the constant-speed part holds them: the speed runs move 12 L0 after
// a 0.5 ms ramp, so 2 x 4 L0 fit; the quasi-static run moves 4 L0 (its ramp takes part of it),
// so it keeps its usual window (the minimum of 2 periods) and is not judged by halves. half_travel
// only with the test, and a test the reader does not know, are errors at their key.
TEST(StudyFile, HalvesWindowsAreTwoHalvesOfTravel) {
  capsph::testing::TempDir dir;
  const std::string start = smoke_study_start() + R"(speeds = [3e-2, 3e-3]
travel = 2e-4
speed_travel = 6e-4
window = 0.004
directions = ["receding"]
interfacial = [true]

[study.quasi_static]
speed = 3e-4
hold = 0.004

[study.steady]
tolerance = 1.0
)";
  const std::string path = write(dir, start + "test = \"halves\"\nhalf_travel = 4\n");
  const StudyConfig config = read_study_file(path);
  EXPECT_EQ(config.steady_test, capsph::SteadyTest::halves);
  EXPECT_EQ(config.steady_half_travel, 4);
  std::map<std::string, capsph::StudyRun> by_name;
  for (const auto& r : capsph::plan_study(config)) by_name[r.name] = r;
  for (const char* name : {"receding_eta_v0.03", "receding_eta_v0.003"}) {
    EXPECT_TRUE(by_name.at(name).judged_by_halves) << name;
    EXPECT_EQ(by_name.at(name).window_periods, 8) << name;
  }
  EXPECT_FALSE(by_name.at("receding_eta_quasi_static").judged_by_halves);
  EXPECT_EQ(by_name.at("receding_eta_quasi_static").window_periods, 2);
  // The trend test (the default) keeps the fewest periods as long as `window`.
  const StudyConfig trend = read_study_file(write(dir, start));
  EXPECT_EQ(trend.steady_test, capsph::SteadyTest::trend);
  for (const auto& r : capsph::plan_study(trend)) EXPECT_FALSE(r.judged_by_halves) << r.name;

  std::string file;
  const std::string alone = error_of(start + "half_travel = 4\n", &file);
  EXPECT_NE(alone.find(file + ":21: key 'study.steady.half_travel': only with test = \"halves\""),
            std::string::npos)
      << alone;
  const std::string unknown = error_of(start + "test = \"median\"\n", &file);
  EXPECT_NE(unknown.find(file + ":21: key 'study.steady.test'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("\"halves\""), std::string::npos) << unknown;
}
