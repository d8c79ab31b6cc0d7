// The study file (study/study_file.hpp, docs/study.md): a complete file is read with its
// defaults, the scene path is resolved against the study file's directory, and every error
// names the file, the line and the dotted key, and says what was expected.
#include "scene/scene_reader.hpp"
#include "study/study_file.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>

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
  const std::string file =
      write(dir, valid + "[study.quasi_static]\nspeed = 2e-4\nhold = 0.01\n");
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
  EXPECT_EQ(c.window, 0.004);
  EXPECT_TRUE(c.slip_probe.empty());
  EXPECT_TRUE(c.set.empty());
  EXPECT_EQ(c.steady_tolerance, 2.0);
}

TEST(StudyFile, MissingKey) {
  std::string path;
  const std::string e = error_of(replace(valid, "travel = 2e-4\n", ""), &path);
  EXPECT_EQ(e, path + ":1: key 'study.travel': missing required key in [study]; expected a positive number (m)") << e;
}

TEST(StudyFile, WrongType) {
  std::string path;
  const std::string e = error_of(replace(valid, "viscosity = 0.1", "viscosity = \"thick\""), &path);
  EXPECT_NE(e.find(path + ":5: key 'study.viscosity': expected a positive number"),
            std::string::npos) << e;
  const std::string b = error_of(replace(valid, "[true, false]", "[true, 1]"), &path);
  EXPECT_NE(b.find(path + ":12: key 'study.interfacial[1]': expected true or false"),
            std::string::npos) << b;
}

TEST(StudyFile, NegativeSpeed) {
  std::string path;
  const std::string e = error_of(replace(valid, "6e-3", "-6e-3"), &path);
  EXPECT_NE(e.find(path + ":8: key 'study.speeds[1]': expected a positive number (m/s), got -0.006"),
            std::string::npos) << e;
}

TEST(StudyFile, UnknownDirection) {
  std::string path;
  const std::string e = error_of(replace(valid, "\"receding\"", "\"sideways\""), &path);
  EXPECT_NE(e.find(path + ":11: key 'study.directions': expected an array of distinct strings, "
                          "each \"advancing\" or \"receding\", but element 1 is"),
            std::string::npos) << e;
}

TEST(StudyFile, UnknownKeyAndBadTables) {
  std::string path;
  const std::string e = error_of(replace(valid, "travel =", "travle = 1\ntravel ="), &path);
  EXPECT_NE(e.find(path + ":9: key 'study.travle': unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'travel'?"), std::string::npos) << e;
  const std::string w = error_of(valid + "[study.steady]\nwindow = 0.5\n", &path);
  EXPECT_NE(w.find(path + ":14: key 'study.steady.window': moved: [study] window = SECONDS"),
            std::string::npos) << w;
  // The protocol of docs/study.md: no cap on a run's length, the quasi-static travel is the
  // study's.
  const std::string cap = error_of(replace(valid, "window =", "max_move_time = 0.01\nwindow ="),
                                   &path);
  EXPECT_NE(cap.find(path + ":10: key 'study.max_move_time': removed: every run moves"),
            std::string::npos) << cap;
  const std::string qs =
      error_of(valid + "[study.quasi_static]\nspeed = 2e-4\ntravel = 2e-5\nhold = 0.01\n", &path);
  EXPECT_NE(qs.find(path + ":15: key 'study.quasi_static.travel': removed"), std::string::npos)
      << qs;
  const std::string set = error_of(replace(valid, "window =", "set = [\"time.safety\"]\nwindow ="),
                                   &path);
  EXPECT_NE(set.find(path + ":10: key 'study.set[0]': expected a \"key=value\" override"),
            std::string::npos) << set;
  const std::string none = error_of("[scene]\nname = \"x\"\n", &path);
  EXPECT_NE(none.find(path), std::string::npos) << none;
  EXPECT_NE(none.find("scene"), std::string::npos) << none;
  const std::string syntax = error_of("[study\n", &path);
  EXPECT_EQ(syntax.rfind(path + ": TOML syntax", 0), 0u) << syntax;
}

}  // namespace
