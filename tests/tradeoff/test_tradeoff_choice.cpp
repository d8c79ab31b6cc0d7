// The chooser over the measured speed-accuracy table (tradeoff/tradeoff_choice.hpp,
// docs/tradeoff.md): a table written here with settings whose errors and costs are known, the
// cheapest setting meeting a bound picked, an unmeetable bound refused with the most accurate
// setting named, and a table whose physics revision or resolved physics differ from this
// capsph's reported as stale.
#include "support/case_files.hpp"
#include "support/temp_dir.hpp"
#include "scene/scene_description.hpp"
#include "scene/scene_reader.hpp"
#include "tradeoff/tradeoff_choice.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace {

using namespace capsph;

const std::vector<std::string> overrides{"time.end=0.001", "output.snapshot_interval=0"};

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s)
    out += c == '\n' ? std::string("\\n") : c == '"' ? std::string("\\\"") : std::string(1, c);
  return out + "\"";
}

// A tube-like problem in degrees around a 67.1-degree reference defined by its L0=25um setting.
// `model`: the resolved parameters to record (default: what this capsph resolves).
std::string table_text(int revision, std::string model = "") {
  const std::string scene = capsph::testing::case_path("sessile_drop.toml");
  if (model.empty()) model = describe_scene(read_scene(scene, overrides));
  std::string t =
      "[table]\nformat_version = 1\n\n[[problem]]\nname = \"tube_theta_d\"\n"
      "title = \"dynamic angle\"\nquantity = \"theta_d\"\nunit = \"deg\"\n"
      "reference = 67.1\nreference_source = \"L0=25um\"\n"
      "scene = " +
      toml_string(scene) +
      "\n"
      "overrides = [\"time.end=0.001\", \"output.snapshot_interval=0\"]\n"
      "model = " +
      toml_string(model) +
      "\n"
      "code_version = \"0.1.0\"\ngit_description = \"abc1234\"\n"
      "physics_revision = " +
      std::to_string(revision) + "\n";
  struct Row {
    const char* label;
    const char* knob;
    const char* status;
    double abs, cpu;
    bool comp;
  };
  const Row rows[] = {
      {"default", "default", "ok", 2.43, 28.4, false},
      {"safety=2", "safety", "ok", 2.43, 14.9, false},
      {"range_over_L0=7", "range_over_L0", "ok", 0.21, 31.8, false},
      {"h_over_L0=1.6", "h_over_L0", "ok", 0.54, 27.1, true},
      {"kernel=cubic_spline", "kernel", "not steady", 0.01, 5.0, false},  // never chosen
      {"L0=25um", "L0", "ok", 0.0, 207.0, false},                         // the reference
  };
  for (const Row& r : rows)
    t += "\n[[problem.setting]]\nlabel = \"" + std::string(r.label) + "\"\nknob = \"" + r.knob +
         "\"\nstatus = \"" + r.status + "\"\nmeasured = " + std::to_string(67.1 + r.abs) +
         "\nerror_abs = " + std::to_string(r.abs) +
         "\nerror_rel = " + std::to_string(r.abs / 67.1) + "\ncpu_s = " + std::to_string(r.cpu) +
         "\ncompensation = " + (r.comp ? "true" : "false") + "\nset = [\"time.safety=2.0\"]\n";
  return t;
}

TradeoffTable table_from(const capsph::testing::TempDir& dir, const std::string& text) {
  const auto path = dir.path() / "table.toml";
  std::ofstream(path) << text;
  return read_tradeoff_table(path);
}

const TradeoffSetting* chosen(const TradeoffProblem& p, const std::string& bound) {
  return choose_setting(p, {"ok"}, parse_error_target(bound)).chosen;
}

TEST(TradeoffChoice, TheCheapestSettingMeetingTheBound) {
  capsph::testing::TempDir dir;
  const TradeoffTable t = table_from(dir, table_text(1));
  const TradeoffProblem& p = *t.find("tube_theta_d");
  EXPECT_EQ(chosen(p, "5%")->label, "safety=2");              // 2.43 deg = 3.6 %, half the cost
  EXPECT_EQ(chosen(p, "1%")->label, "h_over_L0=1.6");         // 0.8 %, cheaper than range 7
  EXPECT_EQ(chosen(p, "0.25deg")->label, "range_over_L0=7");  // 0.21 deg; 1.6 is 0.54
  EXPECT_EQ(chosen(p, "0.6 deg")->label, "h_over_L0=1.6");
  // A compensation is chosen only with the honest alternative named beside it.
  const SettingChoice c = choose_setting(p, {"ok"}, parse_error_target("1%"));
  ASSERT_NE(c.without_compensation, nullptr);
  EXPECT_EQ(c.without_compensation->label, "range_over_L0=7");
  EXPECT_EQ(c.candidates, 4u);  // not the not-steady row, not the reference's own row
}

TEST(TradeoffChoice, AnUnmeetableBoundNamesTheMostAccurateSetting) {
  capsph::testing::TempDir dir;
  const TradeoffTable t = table_from(dir, table_text(1));
  const SettingChoice c =
      choose_setting(*t.find("tube_theta_d"), {"ok"}, parse_error_target("0.1%"));
  EXPECT_EQ(c.chosen, nullptr);  // the reference's 0 and the not-steady 0.01 deg do not count
  ASSERT_NE(c.most_accurate, nullptr);
  EXPECT_EQ(c.most_accurate->label, "range_over_L0=7");
}

TEST(TradeoffChoice, StalenessNamesTheRevisionAndThePhysicsThatChanged) {
  capsph::testing::TempDir dir;
  EXPECT_TRUE(staleness(*table_from(dir, table_text(1)).find("tube_theta_d"), 1).empty());
  // This capsph at revision 2, the table measured at 1.
  const auto older = staleness(*table_from(dir, table_text(1)).find("tube_theta_d"), 2);
  ASSERT_EQ(older.size(), 1u);
  EXPECT_NE(older[0].find("measured at physics revision 1, this capsph is at 2"), std::string::npos)
      << older[0];
  // The wall model the table was measured with differs from what the scene resolves to now.
  std::string model =
      describe_scene(read_scene(capsph::testing::case_path("sessile_drop.toml"), overrides));
  const std::string line = "\n[repulsive_wall]\nstrength = ";
  ASSERT_NE(model.find(line), std::string::npos);
  model.replace(model.find(line) + line.size(), 3, "9.5");
  const auto changed = staleness(*table_from(dir, table_text(1, model)).find("tube_theta_d"), 1);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_NE(changed[0].find("in the table '[repulsive_wall] strength = 9.5"), std::string::npos)
      << changed[0];
  // Output cadences and names are not physics.
  std::string renamed =
      describe_scene(read_scene(capsph::testing::case_path("sessile_drop.toml"),
                                {"time.end=0.001", "output.snapshot_interval=0",
                                 "output.series_interval=1e-3", "scene.name=other"}));
  const auto same = staleness(*table_from(dir, table_text(1, renamed)).find("tube_theta_d"), 1);
  EXPECT_TRUE(same.empty()) << same.front();
}

TEST(TradeoffChoice, TheWallModelIsTheWallTablesOfTheModel) {
  capsph::testing::TempDir dir;
  const TradeoffTable t = table_from(dir, table_text(1));
  // The sessile case: the extrapolated wall with the Monaghan-Kajtar force as its guard
  // (cases/sessile_drop.toml), no interfacial viscosity.
  const std::string w = wall_model(*t.find("tube_theta_d"));
  EXPECT_EQ(w.rfind("[boundary] model = \"extrapolated\", viscous = \"free_slip\"; ", 0), 0u) << w;
  EXPECT_NE(w.find("; [repulsive_wall] strength = 3.0, range = 2.25e-05"), std::string::npos) << w;
  EXPECT_EQ(w.find("[[wall]]"), std::string::npos) << w;
  EXPECT_EQ(w.find("interfacial"), std::string::npos) << w;
  EXPECT_EQ(w.find(';'), w.rfind(';')) << w;  // two tables
}

TEST(TradeoffChoice, ErrorBounds) {
  EXPECT_DOUBLE_EQ(parse_error_target("1%").value, 0.01);
  EXPECT_DOUBLE_EQ(parse_error_target("2.5 %").value, 0.025);
  EXPECT_DOUBLE_EQ(parse_error_target("0.01").value, 0.01);
  EXPECT_FALSE(parse_error_target("0.01").degrees);
  EXPECT_TRUE(parse_error_target("0.5deg").degrees);
  EXPECT_TRUE(parse_error_target("0.5\u00b0").degrees);
  for (const char* bad : {"", "-1%", "0", "abc", "1%%", "1 m", "nan"})
    EXPECT_THROW(parse_error_target(bad), std::invalid_argument) << bad;
}

TEST(TradeoffChoice, DegreesOnlyForAngles) {
  capsph::testing::TempDir dir;
  std::string text = table_text(1);
  text.replace(text.find("unit = \"deg\""), 12, "unit = \"m\"");
  const TradeoffTable t = table_from(dir, text);
  EXPECT_THROW(choose_setting(*t.find("tube_theta_d"), {"ok"}, parse_error_target("1deg")),
               std::invalid_argument);
}

TEST(TradeoffTable, MalformedTablesNameFileLineAndKey) {
  capsph::testing::TempDir dir;
  std::string typo = table_text(1);
  typo.replace(typo.find("cpu_s = "), 5, "cpus_");
  try {
    table_from(dir, typo);
    FAIL() << "no exception";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("table.toml:"), std::string::npos) << what;
    EXPECT_NE(what.find("cpus_"), std::string::npos) << what;
  }
  std::string no_default = table_text(1);
  no_default.replace(no_default.find("knob = \"default\""), 16, "knob = \"safety\"");
  EXPECT_THROW(table_from(dir, no_default), SceneError);
}

}  // namespace
