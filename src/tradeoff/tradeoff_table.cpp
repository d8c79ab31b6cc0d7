#include "tradeoff/tradeoff_table.hpp"

#include "scene/scene_toml.hpp"
#include "scene/utf8_check.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

namespace capsph {

namespace {

using detail::Range;
using detail::Table;

constexpr double none = std::numeric_limits<double>::quiet_NaN();

// An array of strings (possibly empty); absent: empty.
std::vector<std::string> strings(const Table& t, const std::string& key) {
  const toml::value* v = t.find(key);
  if (!v) return {};
  if (!v->is_array())
    t.fail(key, "expected an array of strings, got " + detail::describe_value(*v));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v->as_array().size(); ++i) {
    const toml::value& item = v->as_array()[i];
    if (!item.is_string())
      detail::fail(t.context(), &item, t.key_path(key) + "[" + std::to_string(i) + "]",
                   "expected a string, got " + detail::describe_value(item));
    out.push_back(item.as_string().str);
  }
  return out;
}

// A number that may be absent (NaN) or, as the sweep writes it, nan / inf.
double optional_real(const Table& t, const std::string& key, const char* unit) {
  const toml::value* v = t.find(key);
  if (!v) return none;
  if (v->is_floating() && !std::isfinite(v->as_floating())) return v->as_floating();
  return t.real(key, Range::any(), unit);
}

TradeoffSetting read_setting(const Table& s, const std::string& unit) {
  TradeoffSetting out;
  out.label = s.string("label");
  out.knob = s.string("knob");
  out.status = s.string("status");
  out.measured = optional_real(s, "measured", unit.c_str());
  out.scatter = optional_real(s, "scatter", unit.c_str());
  out.error_abs = optional_real(s, "error_abs", unit.c_str());
  out.error_rel = optional_real(s, "error_rel", "");
  out.change_rel = optional_real(s, "change_rel", "");
  out.cpu_s = optional_real(s, "cpu_s", "s");
  out.compensation = s.boolean("compensation", false);
  out.set = strings(s, "set");
  return out;
}

TradeoffProblem read_problem(const Table& p, const std::filesystem::path& dir) {
  TradeoffProblem out;
  out.name = p.string("name");
  out.title = p.string("title");
  out.quantity = p.string("quantity");
  out.unit = p.string("unit");
  out.reference = p.real("reference", Range::any(), out.unit.c_str());
  out.reference_source = p.string("reference_source");
  out.reference_text = p.string("reference_text", "");
  const std::filesystem::path scene = p.string("scene");
  out.scene = (scene.is_absolute() ? scene : dir / scene).lexically_normal().string();
  out.overrides = strings(p, "overrides");
  out.model = p.string("model");
  out.code_version = p.string("code_version", "");
  out.git_description = p.string("git_description", "");
  out.build = p.string("build", "");
  out.physics_revision =
      static_cast<int>(p.integer("physics_revision", 1, 1000000, "a physics revision", 0));
  for (const Table& s :
       p.tables("setting", "[[problem.setting]]",
                {"label", "knob", "value", "status", "measured", "scatter", "error_abs",
                 "error_rel", "change_rel", "cpu_s", "compensation", "set"}))
    out.settings.push_back(read_setting(s, out.unit));
  int defaults = 0;
  for (const TradeoffSetting& s : out.settings) defaults += s.knob == "default";
  if (defaults != 1)
    p.fail_here("expected exactly one [[problem.setting]] with knob = \"default\", found " +
                std::to_string(defaults));
  return out;
}

}  // namespace

const TradeoffSetting& TradeoffProblem::default_setting() const {
  for (const TradeoffSetting& s : settings)
    if (s.knob == "default") return s;
  return settings.front();  // not reached: the reader refuses a problem without one
}

const TradeoffProblem* TradeoffTable::find(const std::string& name) const {
  for (const TradeoffProblem& p : problems)
    if (p.name == name) return &p;
  return nullptr;
}

TradeoffTable read_tradeoff_table(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw make_scene_error(SourceLocation{file, 0, ""}, "cannot open the tradeoff table");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (const std::string bad = describe_invalid_utf8(text); !bad.empty())
    throw make_scene_error(SourceLocation{file, 0, ""}, "cannot read the tradeoff table: " + bad);
  toml::value root;
  try {
    std::istringstream text_in(text);
    root = toml::parse(text_in, file);
  } catch (const toml::syntax_error& e) {
    throw make_scene_error(SourceLocation{file, 0, ""}, std::string("TOML syntax: ") + e.what());
  }
  const detail::ReadContext ctx{file};
  const Table top(ctx, &root, "", "the top level", {"table", "problem"});
  const Table head =
      top.table("table", "[table]",
                {"format_version", "written", "sweep", "source", "cost", "choosable_status"});
  if (!head.present()) top.fail("table", "missing: the table starts with a [table] header");
  TradeoffTable t;
  t.file = file;
  t.format_version = static_cast<int>(head.integer("format_version", 1, 1000, "a format version"));
  if (t.format_version != tradeoff_table_format_version)
    head.fail("format_version", "this capsph reads format " +
                                    std::to_string(tradeoff_table_format_version) + ", got " +
                                    std::to_string(t.format_version));
  t.written = head.string("written", "");
  t.sweep = head.string("sweep", "");
  t.source = head.string("source", "");
  t.cost = head.string("cost", "");
  t.choosable_status = strings(head, "choosable_status");
  if (t.choosable_status.empty()) t.choosable_status = {"ok"};
  for (const Table& p :
       top.tables("problem", "[[problem]]",
                  {"name", "title", "quantity", "unit", "reference", "reference_source",
                   "reference_text", "scene", "overrides", "model", "code_version",
                   "git_description", "build", "physics_revision", "setting"}))
    t.problems.push_back(read_problem(p, path.parent_path()));
  if (t.problems.empty()) top.fail("problem", "missing: the table has no [[problem]]");
  return t;
}

}  // namespace capsph
