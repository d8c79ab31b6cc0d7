#include "study/study_file.hpp"

#include "scene/utf8_check.hpp"

#include "core/toml_text.hpp"
#include "scene/scene_toml.hpp"

#include <toml.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace capsph {

const char* direction_name(StudyDirection d) {
  return d == StudyDirection::advancing ? "advancing" : "receding";
}

namespace {

using detail::Range;
using detail::Table;

// The elements of a non-empty array `key`, each checked by `element` (which fails with the
// element's dotted key, e.g. "study.speeds[2]").
template <class T, class Element>
std::vector<T> array_of(const Table& t, const std::string& key, const std::string& expected,
                        Element element) {
  const toml::value* v = t.find(key);
  if (!v) t.fail(key, "missing required key in [study]; expected " + expected);
  if (!v->is_array() || v->as_array().empty())
    t.fail(key, "expected " + expected + ", got " + detail::describe_value(*v));
  std::vector<T> out;
  const auto& items = v->as_array();
  for (std::size_t i = 0; i < items.size(); ++i)
    out.push_back(element(items[i], key + "[" + std::to_string(i) + "]"));
  return out;
}

[[noreturn]] void fail_element(const Table& t, const toml::value& v, const std::string& key,
                               const std::string& expected) {
  detail::fail(t.context(), &v, t.key_path(key),
               "expected " + expected + ", got " + detail::describe_value(v));
}

std::vector<double> positive_numbers(const Table& t, const std::string& key, const char* unit) {
  const std::string expected = std::string("a non-empty array of positive numbers (") + unit + ")";
  auto numbers =
      array_of<double>(t, key, expected, [&](const toml::value& v, const std::string& k) {
        double x = 0;
        if (v.is_integer())
          x = static_cast<double>(v.as_integer());
        else if (v.is_floating())
          x = v.as_floating();
        else
          fail_element(t, v, k, std::string("a positive number (") + unit + ")");
        if (!(x > 0) || !std::isfinite(x))
          fail_element(t, v, k, std::string("a positive number (") + unit + ")");
        return x;
      });
  return numbers;
}

template <class T>
void require_distinct(const Table& t, const std::string& key, const std::vector<T>& items) {
  for (std::size_t i = 0; i < items.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (items[i] == items[j])
        t.fail(key, "element " + std::to_string(i) + " repeats element " + std::to_string(j) +
                        ": every entry must be distinct");
}

void read_quasi_static(const Table& study, StudyConfig& c) {
  const Table q = study.table("quasi_static", "[study.quasi_static]",
                              {"speed", "travel", "hold", "rest_branches"});
  if (!q.present()) return;
  if (q.has("travel"))
    q.fail("travel",
           "removed: the quasi-static run moves the study's travel, like every run "
           "(at least 4 lattice spacings); delete this key");
  c.quasi_static.enabled = true;
  c.quasi_static.speed = q.real("speed", Range::positive(), "m/s");
  c.quasi_static.hold = q.real("hold", Range::positive(), "s");
  c.quasi_static.one_rest_branch = q.choice("rest_branches", {"each", "one"}, "each") == "one";
}

void read_steady(const Table& study, StudyConfig& c) {
  const Table s =
      study.table("steady", "[study.steady]", {"window", "tolerance", "test", "half_travel"});
  if (s.has("window"))
    s.fail("window",
           "moved: [study] window = SECONDS, the length of every averaging window (the "
           "same for the static, dynamic and quasi-static angles)");
  c.steady_tolerance = s.real("tolerance", Range::positive(), "degrees", c.steady_tolerance);
  c.steady_test = s.choice("test", {"trend", "halves"}, "trend") == "halves" ? SteadyTest::halves
                                                                             : SteadyTest::trend;
  c.steady_half_travel = static_cast<int>(
      s.integer("half_travel", 1, 1000, "lattice spacings of travel", c.steady_half_travel));
  if (s.has("half_travel") && c.steady_test != SteadyTest::halves)
    s.fail("half_travel", "only with test = \"halves\"");
}

StudyConfig interpret(const toml::value& root, const detail::ReadContext& ctx) {
  StudyConfig c;
  c.file = ctx.file;
  const Table top(ctx, &root, "", "the top level", {"study"});
  const Table study = top.table(
      "study", "[study]",
      {"name",         "scene",           "jobs",       "threads",     "probes",       "motion",
       "viscosity",    "surface_tension", "relax",      "ramp",        "speeds",       "travel",
       "speed_travel", "max_move_time",   "directions", "interfacial", "quasi_static", "steady",
       "window",       "slip_probe",      "set"});
  if (!study.present()) top.fail("study", "missing: a study file is one [study] table");

  c.name = study.string("name", std::filesystem::path(ctx.file).stem().string());
  // Relative to the study file, so a study runs the same from any working directory.
  const std::filesystem::path scene = study.string("scene");
  c.scene = (scene.is_absolute() ? scene : std::filesystem::path(ctx.file).parent_path() / scene)
                .lexically_normal()
                .string();
  c.jobs = static_cast<int>(study.integer("jobs", 1, 1024, "a number of concurrent runs", 0));
  c.threads = static_cast<int>(study.integer("threads", 1, 1024, "threads per run", 1));
  c.probes =
      array_of<std::string>(study, "probes", "a non-empty array of probe names",
                            [&](const toml::value& v, const std::string& k) {
                              if (!v.is_string() || v.as_string().str.empty())
                                fail_element(study, v, k, "a probe name (a non-empty string)");
                              return v.as_string().str;
                            });
  require_distinct(study, "probes", c.probes);
  c.motion = static_cast<int>(study.integer("motion", 0, 1000000, "an index into [[motion]]", 0));
  c.viscosity = study.real("viscosity", Range::positive(), "Pa s");
  c.surface_tension = study.real("surface_tension", Range::positive(), "N/m");
  c.relax = study.real("relax", Range::positive(), "s");
  c.ramp = study.real("ramp", Range::non_negative(), "s", 0);
  c.speeds = positive_numbers(study, "speeds", "m/s");
  require_distinct(study, "speeds", c.speeds);
  c.travel = study.real("travel", Range::positive(), "m");
  c.speed_travel = study.real("speed_travel", Range::positive(), "m", c.travel);
  if (c.speed_travel < c.travel)
    study.fail("speed_travel", "expected at least `travel` (" + toml_float(c.travel) +
                                   " m): every run moves the substrate at least that far");
  if (study.has("max_move_time"))
    study.fail("max_move_time",
               "removed: every run moves the substrate `travel` metres (at "
               "least 4 lattice spacings), however long that takes; delete it");
  c.window = study.real("window", Range::positive(), "s");
  c.slip_probe = study.string("slip_probe", "");
  if (study.has("set"))
    c.set = array_of<std::string>(
        study, "set", "an array of \"key=value\" scene overrides",
        [&](const toml::value& v, const std::string& k) {
          if (!v.is_string() || v.as_string().str.find('=') == std::string::npos)
            fail_element(study, v, k, "a \"key=value\" override");
          return v.as_string().str;
        });
  for (const std::string& d : study.choices("directions", {"advancing", "receding"}))
    c.directions.push_back(d == "advancing" ? StudyDirection::advancing : StudyDirection::receding);
  if (c.directions.empty()) study.fail("directions", "expected at least one direction");
  c.interfacial = array_of<bool>(study, "interfacial", "a non-empty array of booleans",
                                 [&](const toml::value& v, const std::string& k) {
                                   if (!v.is_boolean()) fail_element(study, v, k, "true or false");
                                   return v.as_boolean();
                                 });
  require_distinct(study, "interfacial", c.interfacial);
  read_quasi_static(study, c);
  read_steady(study, c);
  return c;
}

}  // namespace

StudyConfig read_study_file(const std::string& path) {
  const detail::ReadContext ctx{path};
  std::ifstream in(path, std::ios::binary);
  if (!in) throw make_scene_error(SourceLocation{path, 0, ""}, "cannot open the study file");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (const std::string bad = describe_invalid_utf8(text); !bad.empty())
    throw make_scene_error(SourceLocation{path, 0, ""}, "cannot read the study file: " + bad);
  toml::value root;
  try {
    std::istringstream text_in(text);
    root = toml::parse(text_in, path);
  } catch (const toml::syntax_error& e) {
    throw make_scene_error(SourceLocation{path, 0, ""}, std::string("TOML syntax: ") + e.what());
  }
  return interpret(root, ctx);
}

}  // namespace capsph
