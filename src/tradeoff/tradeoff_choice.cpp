#include "tradeoff/tradeoff_choice.hpp"

#include "calibration/scene_calibration.hpp"
#include "scene/scene_description.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace capsph {

namespace {

// The physics part of a resolved-parameter text: every line outside the [scene] and [output]
// tables (a name and output cadences do not change an answer), provenance comments dropped.
std::vector<std::string> physics_lines(const std::string& text) {
  std::istringstream in(text);
  std::string uncommented, line;
  while (std::getline(in, line))
    if (line.rfind("#", 0) != 0) uncommented += line + "\n";
  std::vector<std::string> out;
  for (const std::string& l : parameter_lines(uncommented))
    if (l.rfind("[scene]", 0) != 0 && l.rfind("[output]", 0) != 0) out.push_back(l);
  return out;
}

std::string first_difference(const std::vector<std::string>& here,
                             const std::vector<std::string>& table) {
  std::size_t k = 0;
  while (k < here.size() && k < table.size() && here[k] == table[k]) ++k;
  const std::string mine = k < here.size() ? "'" + here[k] + "'" : "nothing";
  const std::string theirs = k < table.size() ? "'" + table[k] + "'" : "nothing";
  return "here " + mine + ", in the table " + theirs;
}

}  // namespace

ErrorTarget parse_error_target(const std::string& text) {
  ErrorTarget t;
  t.text = text;
  std::string number = text;
  auto strip = [&number](const std::string& suffix) {
    if (number.size() >= suffix.size() &&
        number.compare(number.size() - suffix.size(), suffix.size(), suffix) == 0) {
      number.erase(number.size() - suffix.size());
      while (!number.empty() && number.back() == ' ') number.pop_back();
      return true;
    }
    return false;
  };
  const bool percent = strip("%");
  t.degrees = !percent && (strip("deg") || strip("degrees") || strip("\u00b0"));
  char* end = nullptr;
  const double v = number.empty() ? NAN : std::strtod(number.c_str(), &end);
  if (number.empty() || end != number.c_str() + number.size() || !(v > 0) || !std::isfinite(v))
    throw std::invalid_argument("--error '" + text +
                                "': expected a positive relative error "
                                "(\"1%\" or \"0.01\") or, for an angle, degrees (\"0.5deg\")");
  t.value = percent ? v / 100 : v;
  return t;
}

double error_in(const TradeoffSetting& s, const ErrorTarget& target) {
  return target.degrees ? s.error_abs : s.error_rel;
}

SettingChoice choose_setting(const TradeoffProblem& problem,
                             const std::vector<std::string>& choosable_status,
                             const ErrorTarget& target) {
  if (target.degrees && !problem.is_angle())
    throw std::invalid_argument("--error '" + target.text + "': " + problem.name + " measures " +
                                problem.quantity + " in " + problem.unit +
                                ", not an angle: give a relative error (\"1%\")");
  SettingChoice c;
  auto cheaper = [](const TradeoffSetting* a, const TradeoffSetting* b) {
    return !b || a->cpu_s < b->cpu_s;
  };
  for (const TradeoffSetting& s : problem.settings) {
    const bool status_ok = std::find(choosable_status.begin(), choosable_status.end(), s.status) !=
                           choosable_status.end();
    const bool defines_reference = s.label == problem.reference_source;
    const double error = error_in(s, target);
    if (!status_ok || defines_reference || !std::isfinite(error) || !(s.cpu_s > 0)) continue;
    ++c.candidates;
    if (!c.most_accurate || error < error_in(*c.most_accurate, target)) c.most_accurate = &s;
    if (error > target.value) continue;
    if (cheaper(&s, c.chosen)) c.chosen = &s;
    if (!s.compensation && cheaper(&s, c.without_compensation)) c.without_compensation = &s;
  }
  if (c.chosen && !c.chosen->compensation) c.without_compensation = nullptr;
  return c;
}

std::vector<std::string> staleness(const TradeoffProblem& problem, int physics_revision) {
  std::vector<std::string> reasons;
  if (problem.physics_revision == 0)
    reasons.push_back("the table does not record the physics revision it was measured with");
  else if (problem.physics_revision != physics_revision)
    reasons.push_back("measured at physics revision " + std::to_string(problem.physics_revision) +
                      ", this capsph is at " + std::to_string(physics_revision) +
                      (problem.physics_revision < physics_revision
                           ? ": the physics changed since"
                           : ": the table is newer than this capsph"));
  try {
    Scene scene = read_calibrated_scene(problem.scene, problem.overrides);
    const auto here = physics_lines(describe_scene(scene));
    const auto table = physics_lines(problem.model);
    if (here != table)
      reasons.push_back("its scene (" + problem.scene +
                        " with the table's --set values) resolves to other physics than was "
                        "measured: " +
                        first_difference(here, table));
  } catch (const std::exception& e) {
    reasons.push_back("its scene no longer reads with the table's --set values: " +
                      std::string(e.what()));
  }
  return reasons;
}

std::string wall_model(const TradeoffProblem& problem) {
  std::string out, table;
  for (const std::string& line : physics_lines(problem.model)) {
    const std::string header = line.substr(0, line.find(' '));  // "[repulsive_wall]", "[[wall]]"
    const bool walls =
        (header.find("wall") != std::string::npos ||
         header.find("interfacial") != std::string::npos || header == "[boundary]") &&
        header != "[[wall]]";
    if (!walls || line == header) continue;
    const std::string entry = line.substr(header.size() + 1);
    out += header == table ? ", " + entry : (out.empty() ? "" : "; ") + header + " " + entry;
    table = header;
  }
  return out.empty() ? "none" : out;
}

}  // namespace capsph
