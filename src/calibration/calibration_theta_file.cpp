// The contact-angle calibration file (TOML) that `capsph calibrate --contact-angle` writes and
// scenes read through [[pair_force.strength]] contact_angle / calibration.
#include "calibration/calibration_theta.hpp"

#include "scene/utf8_check.hpp"

#include "core/version.hpp"
#include "output/run_record.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include <toml.hpp>

namespace capsph {

std::string inputs_fingerprint(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// ---- The calibration file --------------------------------------------------------------------

std::string theta_calibration_toml(const ThetaCalibration& cal, const std::string& inputs,
                                   const std::string& backend) {
  std::ostringstream o;
  o << "# capsph contact-angle calibration from sessile drops (docs/sessile.md)\n"
    << "# Scenes use it with [[pair_force.strength]] contact_angle = DEGREES, calibration = FILE\n"
    << "[calibration]\n"
    << "kind = \"contact_angle\"\n"
    << "inputs_fingerprint = \"" << inputs_fingerprint(inputs) << "\"\n"
    << "code_version = " << toml_string(version_string()) << "\n"
    << "git_description = " << toml_string(git_description()) << "\n"
    << "backend = " << toml_string(backend) << "\n"
    << "branch = \"" << branch_name(cal.branch) << "\"  # the branch scenes get\n"
    << "liquid_strength = " << toml_float(cal.liquid_strength) << "  # s_ll (N/m)\n"
    << "inputs = " << toml_string(inputs, true) << "\n";
  auto fit_table = [&](const char* name, const ThetaFit& f) {
    o << "\n[" << name << "]  # cos theta = intercept + slope * s_ls/s_ll, least squares\n"
      << "branch = \"" << branch_name(f.branch) << "\"\n"
      << "slope = " << toml_float(f.slope) << "\n"
      << "intercept = " << toml_float(f.intercept) << "\n"
      << "rms_residual = " << toml_float(f.rms_residual) << "  # of cos theta\n"
      << "max_residual_degrees = " << toml_float(f.max_residual_degrees) << "\n";
  };
  fit_table("fit", cal.fit);
  if (!cal.other.ratios.empty()) fit_table("other_fit", cal.other);
  for (std::size_t k = 0; k < cal.ratios.size(); ++k) {
    o << "\n[[point]]\n"
      << "ratio = " << toml_float(cal.ratios[k]) << "  # s_ls/s_ll\n"
      << "strength = " << toml_float(cal.ratios[k] * cal.liquid_strength) << "  # s_ls (N/m)\n";
    if (cal.advancing[k] >= 0)
      o << "theta_advancing = " << toml_float(cal.advancing[k]) << "  # degrees, fitted\n"
        << "theta_advancing_cap = " << toml_float(cal.advancing_cap[k]) << "  # 2 atan(2H/L)\n";
    if (cal.receding[k] >= 0)
      o << "theta_receding = " << toml_float(cal.receding[k]) << "\n"
        << "theta_receding_cap = " << toml_float(cal.receding_cap[k]) << "\n";
    for (const SessileRun& r : cal.runs) {
      if (r.ratio != cal.ratios[k]) continue;
      const std::string b = branch_name(r.start);
      o << b << "_left = " << toml_float(r.final_angle.left) << "\n"
        << b << "_right = " << toml_float(r.final_angle.right) << "\n"
        << b << "_steady = " << (r.steady ? "true" : "false") << "\n"
        << b << "_time = " << toml_float(r.time) << "  # s simulated\n"
        << b << "_steps = " << r.steps << "\n"
        << b << "_min_gap = " << toml_float(r.min_gap) << "  # m, lowest liquid - top solid row\n"
        << b << "_max_speed = " << toml_float(r.max_speed) << "  # m/s, final state\n"
        << b << "_wall_seconds = " << toml_float(r.wall_seconds) << "\n";
    }
  }
  return o.str();
}

namespace {

// Reads one calibration file; every error names the file, the line when known, the key and what
// was expected.
class CalibrationFileReader {
 public:
  explicit CalibrationFileReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const toml::value* at, const std::string& key,
                         const std::string& expected) const {
    std::string where = file_;
    if (at && at->location().line() > 0) where += ":" + std::to_string(at->location().line());
    throw std::invalid_argument(where + ": key '" + key + "': " + expected);
  }

  const toml::value& table(const toml::value& parent, const std::string& key,
                           const std::string& path) const {
    if (!parent.contains(key)) fail(nullptr, path, "missing: expected a table [" + path + "]");
    const toml::value& v = parent.at(key);
    if (!v.is_table()) fail(&v, path, "expected a table, found " + type_of(v));
    return v;
  }
  const toml::value* optional(const toml::value& t, const std::string& key) const {
    return t.contains(key) ? &t.at(key) : nullptr;
  }
  const toml::value& required(const toml::value& t, const std::string& key, const std::string& path,
                              const std::string& expected) const {
    if (!t.contains(key)) fail(&t, path, "missing: expected " + expected);
    return t.at(key);
  }
  std::string string(const toml::value& t, const std::string& key, const std::string& path) const {
    const toml::value& v = required(t, key, path, "a string");
    if (!v.is_string()) fail(&v, path, "expected a string, found " + type_of(v));
    return v.as_string().str;
  }
  Real number(const toml::value& v, const std::string& path) const {
    if (v.is_floating()) return v.as_floating();
    if (v.is_integer()) return static_cast<Real>(v.as_integer());
    fail(&v, path, "expected a number, found " + type_of(v));
  }
  Real number(const toml::value& t, const std::string& key, const std::string& path) const {
    return number(required(t, key, path, "a number"), path);
  }
  Real angle(const toml::value& v, const std::string& path) const {
    const Real d = number(v, path);
    if (!(d >= 0 && d <= 180))
      fail(&v, path, "expected an angle in degrees in [0, 180], found " + format(d));
    return d;
  }

  static std::string type_of(const toml::value& v) {
    switch (v.type()) {
      case toml::value_t::integer:
        return "an integer";
      case toml::value_t::floating:
        return "a number";
      case toml::value_t::boolean:
        return "a boolean";
      case toml::value_t::string:
        return "a string";
      case toml::value_t::array:
        return "an array";
      case toml::value_t::table:
        return "a table";
      default:
        return "a date or time";
    }
  }
  static std::string format(Real x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", x);
    return buf;
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace

ThetaCalibration read_theta_calibration(const std::string& path) {
  const CalibrationFileReader in(path);
  toml::value root;
  try {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw std::runtime_error("cannot open it");
    const std::string text{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
    if (const std::string bad = describe_invalid_utf8(text); !bad.empty())
      throw std::runtime_error(bad);
    std::istringstream text_in(text);
    root = toml::parse(text_in, path);
  } catch (const toml::syntax_error& e) {
    throw std::invalid_argument(path +
                                ": not a valid TOML file (expected a calibration "
                                "written by capsph calibrate --contact-angle):\n" +
                                e.what());
  } catch (const std::exception& e) {
    throw std::invalid_argument(path + ": cannot read the calibration file: " + e.what());
  }
  ThetaCalibration cal;
  cal.file = path;
  const toml::value& head = in.table(root, "calibration", "calibration");
  const std::string kind = in.string(head, "kind", "calibration.kind");
  if (kind != "contact_angle")
    in.fail(&head.at("kind"), "calibration.kind",
            "expected \"contact_angle\" (a file of capsph calibrate --contact-angle), found \"" +
                kind + "\"");
  const std::string inputs = in.string(head, "inputs", "calibration.inputs");
  cal.inputs_fingerprint = in.string(head, "inputs_fingerprint", "calibration.inputs_fingerprint");
  const std::string actual = inputs_fingerprint(inputs);
  if (actual != cal.inputs_fingerprint)
    in.fail(&head.at("inputs_fingerprint"), "calibration.inputs_fingerprint",
            "expected the fingerprint of calibration.inputs, " + actual + ", found " +
                cal.inputs_fingerprint +
                ": the file was edited or damaged; recompute it (capsph calibrate "
                "--contact-angle --force)");
  const std::string branch = in.string(head, "branch", "calibration.branch");
  if (branch != "advancing" && branch != "receding")
    in.fail(&head.at("branch"), "calibration.branch",
            "expected \"advancing\" or \"receding\", found \"" + branch + "\"");
  cal.branch = parse_branch(branch);
  cal.liquid_strength = in.number(head, "liquid_strength", "calibration.liquid_strength");
  if (!(cal.liquid_strength > 0))
    in.fail(&head.at("liquid_strength"), "calibration.liquid_strength",
            "expected a positive strength s_ll (N/m)");

  if (!root.contains("point") || !root.at("point").is_array() ||
      root.at("point").as_array().empty())
    in.fail(root.contains("point") ? &root.at("point") : nullptr, "point",
            "expected a non-empty table of measured points [[point]] ratio = ..., theta_" + branch +
                " = ... (at least two)");
  const auto& points = root.at("point").as_array();
  if (points.size() < 2)
    in.fail(&points.front(), "point", "expected at least two [[point]] entries for a fit, found 1");
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::string p = "point[" + std::to_string(k) + "]";
    const toml::value& pt = points[k];
    if (!pt.is_table()) in.fail(&pt, p, "expected a table, found " + in.type_of(pt));
    const Real r = in.number(pt, "ratio", p + ".ratio");
    if (!(r > 0)) in.fail(&pt.at("ratio"), p + ".ratio", "expected a positive s_ls/s_ll");
    if (!cal.ratios.empty() && !(r > cal.ratios.back()))
      in.fail(&pt.at("ratio"), p + ".ratio",
              "expected the ratios to increase from point to point, found " + in.format(r) +
                  " after " + in.format(cal.ratios.back()));
    cal.ratios.push_back(r);
    const std::pair<const char*, std::vector<Real>*> columns[] = {
        {"theta_advancing", &cal.advancing},
        {"theta_receding", &cal.receding},
        {"theta_advancing_cap", &cal.advancing_cap},
        {"theta_receding_cap", &cal.receding_cap}};
    for (const auto& [key, column] : columns) {
      const toml::value* v = in.optional(pt, key);
      column->push_back(v ? in.angle(*v, p + "." + key) : -1);
    }
    if (!in.optional(pt, "theta_" + branch))
      in.fail(&pt, p + ".theta_" + branch,
              "missing: expected the " + branch + " angle (degrees) of the calibrated branch");
  }
  const toml::value& fit = in.table(root, "fit", "fit");
  cal.fit.branch = cal.branch;
  cal.fit.ratios = cal.ratios;
  cal.fit.degrees = cal.branch == ThetaBranch::advancing ? cal.advancing : cal.receding;
  cal.fit.slope = in.number(fit, "slope", "fit.slope");
  cal.fit.intercept = in.number(fit, "intercept", "fit.intercept");
  cal.fit.rms_residual = in.number(fit, "rms_residual", "fit.rms_residual");
  cal.fit.max_residual_degrees = in.number(fit, "max_residual_degrees", "fit.max_residual_degrees");
  const ThetaBranch other =
      cal.branch == ThetaBranch::advancing ? ThetaBranch::receding : ThetaBranch::advancing;
  if (root.contains("other_fit") && cal.has(other)) {
    const toml::value& o = in.table(root, "other_fit", "other_fit");
    cal.other.branch = other;
    cal.other.ratios = cal.ratios;
    cal.other.degrees = other == ThetaBranch::advancing ? cal.advancing : cal.receding;
    cal.other.slope = in.number(o, "slope", "other_fit.slope");
    cal.other.intercept = in.number(o, "intercept", "other_fit.intercept");
    cal.other.rms_residual = in.number(o, "rms_residual", "other_fit.rms_residual");
    cal.other.max_residual_degrees =
        in.number(o, "max_residual_degrees", "other_fit.max_residual_degrees");
  }
  return cal;
}

}  // namespace capsph
