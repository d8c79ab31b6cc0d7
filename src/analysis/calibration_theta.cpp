#include "analysis/calibration_theta.hpp"

#include "analysis/liquid_field.hpp"
#include "core/version.hpp"
#include "output/profiling_region.hpp"
#include "output/run_record.hpp"
#include "scene/particle_builder.hpp"
#include "solver/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <toml.hpp>

namespace capsph {

namespace {

constexpr Real pi = 3.14159265358979323846;
constexpr Real degree = pi / 180;

[[noreturn]] void bad_scene(const std::string& what) {
  throw std::invalid_argument("contact-angle calibration: " + what);
}

// The materials of the calibration: the first fluid block's (liquid) and the first solid
// block's or wall's (solid).
struct Pair {
  int block = -1;
  std::size_t liquid = 0, solid = 0;
};

Pair find_pair(const Scene& scene) {
  Pair p;
  int solid = -1;
  for (std::size_t b = 0; b < scene.blocks.size(); ++b) {
    const Block& blk = scene.blocks[b];
    if (blk.kind == ParticleKind::fluid && p.block < 0) p.block = static_cast<int>(b);
    if (blk.kind == ParticleKind::solid && solid < 0) solid = blk.material;
  }
  if (solid < 0 && !scene.walls.empty()) solid = scene.walls.front().material;
  if (p.block < 0) bad_scene("the scene has no fluid block (the drop)");
  if (scene.blocks[static_cast<std::size_t>(p.block)].shape != BlockShape::rectangle)
    bad_scene("the drop (block '" + scene.blocks[static_cast<std::size_t>(p.block)].name +
              "') must be a rectangle on the wall");
  if (solid < 0) bad_scene("the scene has no solid block or wall");
  if (scene.pair_force.shape == PairForceShape::none) bad_scene("the scene has no pair force");
  if (!scene.repulsive_wall.enabled)
    bad_scene("the scene has no [repulsive_wall]: nothing keeps the liquid out of the solid");
  p.liquid = static_cast<std::size_t>(scene.blocks[static_cast<std::size_t>(p.block)].material);
  p.solid = static_cast<std::size_t>(solid);
  if (p.liquid == p.solid) bad_scene("the drop and the wall share one material");
  return p;
}

Real strength_of(const Scene& scene, std::size_t a, std::size_t b) {
  return scene.pair_force.strength.at(a * scene.materials.size() + b);
}

struct Line {
  Real slope = 0, intercept = 0;
};

Line least_squares(const std::vector<Real>& x, const std::vector<Real>& y) {
  const std::size_t n = x.size();
  Real mx = 0, my = 0;
  for (std::size_t k = 0; k < n; ++k) {
    mx += x[k];
    my += y[k];
  }
  mx /= static_cast<Real>(n);
  my /= static_cast<Real>(n);
  Real sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
  }
  Line l;
  l.slope = sxx > 0 ? sxy / sxx : 0;
  l.intercept = my - l.slope * mx;
  return l;
}

Real mean_of(const std::vector<Real>& v) {
  Real s = 0;
  for (Real x : v) s += x;
  return v.empty() ? 0 : s / static_cast<Real>(v.size());
}

Real std_of(const std::vector<Real>& v) {
  if (v.size() < 2) return 0;
  const Real m = mean_of(v);
  Real s = 0;
  for (Real x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<Real>(v.size() - 1));
}

// One sessile run from `start` at liquid-solid strength ratio * s_ll.
template <class ExecSpace>
SessileRun run_sessile(const Scene& base, const Pair& pair, Real ratio, ThetaBranch start,
                       const ThetaCalibrationSettings& settings, const ContactLineWindow& window) {
  Scene s = base;
  const std::size_t n = s.materials.size();
  const Real s_ll = strength_of(base, pair.liquid, pair.liquid);
  s.pair_force.strength[pair.liquid * n + pair.solid] = ratio * s_ll;
  s.pair_force.strength[pair.solid * n + pair.liquid] = ratio * s_ll;
  s.end_time = settings.max_time;
  if (start == ThetaBranch::receding) {
    // A flat film of the same area: twice as wide, half as high (initial angle
    // 2 atan(2H/L) = 28 degrees for the 1 x 0.5 mm rectangle).
    Block& b = s.blocks[static_cast<std::size_t>(pair.block)];
    const Real cx = 0.5 * (b.min[0] + b.max[0]), w = b.max[0] - b.min[0], hgt = b.max[1] - b.min[1];
    b.min = {cx - w, b.min[1]};
    b.max = {cx + w, b.min[1] + 0.5 * hgt};
    if (b.min[0] - s.pair_force.range < s.domain.xmin || b.max[0] + s.pair_force.range > s.domain.xmax)
      bad_scene("the receding film (block '" + b.name + "' twice as wide) does not fit the domain");
  }
  const auto clock0 = std::chrono::steady_clock::now();
  const ParticleState<Kokkos::HostSpace> initial = build_particles(s);
  const SessileWall wall = find_sessile_wall(initial, s.spacing);
  Simulation<ExecSpace> sim(s, initial);

  SessileRun run;
  run.start = start;
  run.ratio = ratio;
  run.strength = ratio * s_ll;
  run.min_fluid_y = 1e300;
  std::vector<Real> t, left, right, fitted, cap;
  auto lowest_fluid = [&](const ParticleState<Kokkos::HostSpace>& st) {
    for (std::size_t i = 0; i < st.size(); ++i)
      if (st.kind(i) == static_cast<int>(ParticleKind::fluid))
        run.min_fluid_y = std::fmin(run.min_fluid_y, st.y(i));
  };
  std::size_t first = 0;  // first sample inside the steady window
  Real next = 0;
  while (true) {
    const ParticleState<Kokkos::HostSpace> host = sim.host_state();
    lowest_fluid(host);
    if (sim.time() >= next - 1e-12 * settings.sample_interval) {
      const SessileAngle a = measure_sessile_angle(host, s, wall, window);
      t.push_back(sim.time());
      left.push_back(a.left);
      right.push_back(a.right);
      fitted.push_back(a.fitted);
      cap.push_back(a.cap);
      next = sim.time() + settings.sample_interval;
      while (t[first] < sim.time() - settings.steady_window - 1e-12) ++first;
      if (sim.time() >= settings.steady_window - 1e-12 && t.size() - first >= 3) {
        const std::vector<Real> wt(t.begin() + first, t.end()), wa(fitted.begin() + first, fitted.end());
        const Line l = least_squares(wt, wa);
        const auto mm = std::minmax_element(wa.begin(), wa.end());
        const Real change = std::fabs(l.slope * (wt.back() - wt.front()));
        if (change < settings.steady_tolerance &&
            *mm.second - *mm.first < 4 * settings.steady_tolerance) {
          run.steady = true;
          break;
        }
      }
    }
    if (sim.time() >= settings.max_time - 1e-12 * settings.max_time) break;
    sim.limit_next_step(settings.max_time - sim.time());
    sim.step();
  }
  // Means over the window (the last steady_window seconds, steady or not).
  auto window_of = [&](const std::vector<Real>& v, bool drop_invalid) {
    std::vector<Real> w;
    for (std::size_t k = first; k < v.size(); ++k)
      if (!drop_invalid || v[k] > 0) w.push_back(v[k]);
    return w;
  };
  const std::vector<Real> wl = window_of(left, true), wr = window_of(right, true);
  run.final_angle.left = mean_of(wl);
  run.final_angle.right = mean_of(wr);
  run.final_angle.fitted = mean_of(window_of(fitted, false));
  run.final_angle.cap = mean_of(window_of(cap, false));
  run.final_angle.valid = !wl.empty() || !wr.empty();
  run.left_std = std_of(wl);
  run.right_std = std_of(wr);
  run.time = sim.time();
  run.steps = sim.steps();
  run.min_gap = run.min_fluid_y - wall.top_row;
  const ParticleState<Kokkos::HostSpace> last = sim.host_state();
  for (std::size_t i = 0; i < last.size(); ++i)
    if (last.kind(i) == static_cast<int>(ParticleKind::fluid))
      run.max_speed = std::fmax(run.max_speed, std::hypot(last.vx(i), last.vy(i)));
  run.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock0).count();
  return run;
}

}  // namespace

const char* branch_name(ThetaBranch branch) {
  return branch == ThetaBranch::advancing ? "advancing" : "receding";
}

ThetaBranch parse_branch(const std::string& name) {
  if (name == "advancing") return ThetaBranch::advancing;
  if (name == "receding") return ThetaBranch::receding;
  throw std::invalid_argument("unknown branch '" + name + "': expected advancing or receding");
}

bool ThetaCalibration::has(ThetaBranch b) const {
  const std::vector<Real>& v = b == ThetaBranch::advancing ? advancing : receding;
  return !v.empty() && std::all_of(v.begin(), v.end(), [](Real d) { return d >= 0; });
}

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

SessileWall find_sessile_wall(const ParticleState<Kokkos::HostSpace>& state, Real spacing) {
  SessileWall w;
  w.top_row = -1e300;
  for (std::size_t i = 0; i < state.size(); ++i)
    if (state.kind(i) == static_cast<int>(ParticleKind::solid))
      w.top_row = std::fmax(w.top_row, state.y(i));
  if (w.top_row == -1e300) bad_scene("the state has no solid particles");
  w.surface = w.top_row + 0.5 * spacing;
  return w;
}

SessileAngle measure_sessile_angle(const ParticleState<Kokkos::HostSpace>& state,
                                   const Scene& scene, const SessileWall& wall,
                                   const ContactLineWindow& window) {
  SessileAngle a;
  const Real L0 = scene.spacing, h = scene.smoothing_length();
  // Cap formula (physics.md 7): H from the highest particle, L from the lowest row.
  Real ymin = 1e300, ymax = -1e300;
  for (std::size_t i = 0; i < state.size(); ++i)
    if (state.kind(i) == static_cast<int>(ParticleKind::fluid)) {
      ymin = std::fmin(ymin, state.y(i));
      ymax = std::fmax(ymax, state.y(i));
    }
  Real xmin = 1e300, xmax = -1e300;
  for (std::size_t i = 0; i < state.size(); ++i)
    if (state.kind(i) == static_cast<int>(ParticleKind::fluid) && state.y(i) < ymin + 0.5 * L0) {
      xmin = std::fmin(xmin, state.x(i));
      xmax = std::fmax(xmax, state.x(i));
    }
  if (xmax < xmin) return a;
  const Real H = ymax - wall.surface + 0.5 * L0, L = xmax - xmin + L0;
  a.cap = 2 * std::atan(2 * H / L) / degree;

  const Real support = with_smoothing_kernel(scene.kernel, h, [](auto w) { return w.support(); });
  const CellGrid grid = make_cell_grid(scene.domain, support, scene.periodic_x, scene.periodic_y);
  const LiquidField liquid(state, grid, scene.kernel, h, L0);
  const WallLine line{0, wall.surface, 0, 1};
  const ContactAngle l = measure_contact_angle(liquid, line, {1, 0}, window);
  const ContactAngle r = measure_contact_angle(liquid, line, {-1, 0}, window);
  a.left = l.valid ? l.degrees : 0;
  a.right = r.valid ? r.degrees : 0;
  a.valid = l.valid || r.valid;
  a.fitted = l.valid && r.valid ? 0.5 * (a.left + a.right) : l.valid ? a.left : r.valid ? a.right : a.cap;
  return a;
}

ThetaFit fit_theta(ThetaBranch branch, const std::vector<Real>& ratios,
                   const std::vector<Real>& degrees) {
  if (ratios.size() != degrees.size() || ratios.size() < 2)
    throw std::invalid_argument("contact-angle fit: needs at least two measured ratios");
  ThetaFit f;
  f.branch = branch;
  f.ratios = ratios;
  f.degrees = degrees;
  std::vector<Real> c;
  for (Real d : degrees) c.push_back(std::cos(d * degree));
  const Line l = least_squares(ratios, c);
  f.slope = l.slope;
  f.intercept = l.intercept;
  Real ss = 0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const Real line = l.intercept + l.slope * ratios[k];
    ss += (line - c[k]) * (line - c[k]);
    const Real theta_line = std::acos(std::fmax(-1.0, std::fmin(1.0, line))) / degree;
    f.max_residual_degrees = std::fmax(f.max_residual_degrees, std::fabs(theta_line - degrees[k]));
  }
  f.rms_residual = std::sqrt(ss / static_cast<Real>(c.size()));
  return f;
}

template <class ExecSpace>
ThetaCalibration calibrate_contact_angle(const Scene& scene,
                                         const ThetaCalibrationSettings& settings) {
  impl::ProfilingRegion region("capsph::analysis::calibrate_contact_angle");
  const Pair pair = find_pair(scene);
  const Real s_ll = strength_of(scene, pair.liquid, pair.liquid);
  if (!(s_ll > 0)) bad_scene("the liquid's strength with itself (s_ll) must be positive");
  if (!settings.advancing && !settings.receding) bad_scene("neither branch is asked for");
  if ((settings.branch == ThetaBranch::advancing && !settings.advancing) ||
      (settings.branch == ThetaBranch::receding && !settings.receding))
    bad_scene(std::string("the fit's branch (") + branch_name(settings.branch) + ") is not run");
  if (!(settings.sample_interval > 0) || !(settings.steady_window > 0) ||
      !(settings.max_time > 0))
    bad_scene("sample_interval, steady_window and max_time must be positive");
  std::vector<Real> ratios = settings.ratios;
  if (ratios.empty()) ratios = {0.25, 0.5, 0.8, 0.95};
  std::sort(ratios.begin(), ratios.end());
  for (std::size_t k = 0; k < ratios.size(); ++k)
    if (!(ratios[k] > 0) || (k > 0 && ratios[k] == ratios[k - 1]))
      bad_scene("the ratios s_ls/s_ll must be positive and distinct");
  if (ratios.size() < 2) bad_scene("at least two ratios are needed for a fit");
  ContactLineWindow window = settings.window;
  if (window.near == 0 && window.far == 0)
    window = {2 * scene.smoothing_length(), 5 * scene.smoothing_length()};

  ThetaCalibration cal;
  cal.branch = settings.branch;
  cal.liquid_strength = s_ll;
  for (Real r : ratios) {
    cal.ratios.push_back(r);
    for (auto* v : {&cal.advancing, &cal.receding, &cal.advancing_cap, &cal.receding_cap})
      v->push_back(-1);
    for (ThetaBranch b : {ThetaBranch::advancing, ThetaBranch::receding}) {
      if (b == ThetaBranch::advancing ? !settings.advancing : !settings.receding) continue;
      SessileRun run = run_sessile<ExecSpace>(scene, pair, r, b, settings, window);
      if (!run.final_angle.valid) {
        char what[160];
        std::snprintf(what, sizeof what,
                      "no contact line could be measured at s_ls/s_ll = %.4g (%s start)", r,
                      branch_name(b));
        throw std::runtime_error(std::string("contact-angle calibration: ") + what);
      }
      const bool adv = b == ThetaBranch::advancing;
      (adv ? cal.advancing : cal.receding).back() = run.final_angle.fitted;
      (adv ? cal.advancing_cap : cal.receding_cap).back() = run.final_angle.cap;
      cal.runs.push_back(run);
    }
  }
  cal.fit = fit_theta(cal.branch, cal.ratios,
                      cal.branch == ThetaBranch::advancing ? cal.advancing : cal.receding);
  if (settings.advancing && settings.receding) {
    const ThetaBranch o =
        cal.branch == ThetaBranch::advancing ? ThetaBranch::receding : ThetaBranch::advancing;
    cal.other = fit_theta(o, cal.ratios, o == ThetaBranch::advancing ? cal.advancing : cal.receding);
  }
  return cal;
}

#ifdef KOKKOS_ENABLE_SERIAL
template ThetaCalibration calibrate_contact_angle<Kokkos::Serial>(const Scene&,
                                                                  const ThetaCalibrationSettings&);
#endif
#ifdef KOKKOS_ENABLE_OPENMP
template ThetaCalibration calibrate_contact_angle<Kokkos::OpenMP>(const Scene&,
                                                                  const ThetaCalibrationSettings&);
#endif

Real ratio_for_contact_angle(const ThetaCalibration& cal, Real degrees, ThetaBranch branch) {
  const std::string where = (cal.file.empty() ? std::string("the calibration") : cal.file) + ": ";
  if (!cal.has(branch))
    throw std::invalid_argument(where + "contact_angle: the " + branch_name(branch) +
                                " branch was not calibrated (capsph calibrate --contact-angle "
                                "--branch " + branch_name(branch) + " or both)");
  const std::vector<Real>& d = branch == ThetaBranch::advancing ? cal.advancing : cal.receding;
  std::vector<Real> r, c;
  for (std::size_t k = 0; k < cal.ratios.size(); ++k)
    if (d[k] >= 0) {
      r.push_back(cal.ratios[k]);
      c.push_back(std::cos(d[k] * degree));
    }
  const Real target = std::cos(degrees * degree);
  for (std::size_t k = 0; k + 1 < r.size(); ++k) {
    const Real lo = std::fmin(c[k], c[k + 1]), hi = std::fmax(c[k], c[k + 1]);
    if (target >= lo && target <= hi) {
      if (c[k + 1] == c[k]) return r[k];
      return r[k] + (target - c[k]) / (c[k + 1] - c[k]) * (r[k + 1] - r[k]);
    }
  }
  if (r.size() == 1 && target == c[0]) return r[0];
  const auto mm = std::minmax_element(c.begin(), c.end());
  char what[320];
  std::snprintf(what, sizeof what,
                "contact_angle: %.4g degrees is outside the calibrated range %.4g to %.4g degrees "
                "of the %s branch (s_ls/s_ll %.4g to %.4g); expected an angle in that range or a "
                "calibration with more ratios (--ratios)",
                degrees, std::acos(*mm.second) / degree, std::acos(*mm.first) / degree,
                branch_name(branch), r.front(), r.back());
  throw std::invalid_argument(where + what);
}

Real ratio_for_contact_angle(const ThetaCalibration& cal, Real degrees) {
  return ratio_for_contact_angle(cal, degrees, cal.branch);
}

Real strength_for_contact_angle(const ThetaCalibration& cal, Real degrees, Real s_ll) {
  return ratio_for_contact_angle(cal, degrees) * s_ll;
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
  const toml::value& required(const toml::value& t, const std::string& key,
                              const std::string& path, const std::string& expected) const {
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
      case toml::value_t::integer: return "an integer";
      case toml::value_t::floating: return "a number";
      case toml::value_t::boolean: return "a boolean";
      case toml::value_t::string: return "a string";
      case toml::value_t::array: return "an array";
      case toml::value_t::table: return "a table";
      default: return "a date or time";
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
    root = toml::parse(path);
  } catch (const toml::syntax_error& e) {
    throw std::invalid_argument(path + ": not a valid TOML file (expected a calibration "
                                "written by capsph calibrate --contact-angle):\n" + e.what());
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

  if (!root.contains("point") || !root.at("point").is_array() || root.at("point").as_array().empty())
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
  cal.fit.max_residual_degrees =
      in.number(fit, "max_residual_degrees", "fit.max_residual_degrees");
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
