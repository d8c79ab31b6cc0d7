// The contact-angle calibration (docs/capillary.md): sessile drops at a series of liquid-solid
// strength ratios, each run until its angle is steady, cos(theta) fitted against the ratio per
// branch, and the inverse (the ratio for an angle). Over 400 lines because the run, its
// steadiness test and the fit share the sessile set-up and its settings; each half alone would
// expose them.
#include "calibration/calibration_theta.hpp"

#include "analysis/line_fit.hpp"
#include "analysis/liquid_field.hpp"
#include "core/execution_spaces.hpp"
#include "core/kokkos_compat.hpp"
#include "output/profiling_region.hpp"
#include "scene/pair_force.hpp"
#include "scene/particle_builder.hpp"
#include "solver/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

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
  if (!pair_force_of(scene)) bad_scene("the scene has no pair force");
  p.liquid = static_cast<std::size_t>(scene.blocks[static_cast<std::size_t>(p.block)].material);
  p.solid = static_cast<std::size_t>(solid);
  if (p.liquid == p.solid) bad_scene("the drop and the wall share one material");
  return p;
}

Real strength_of(const Scene& scene, std::size_t a, std::size_t b) {
  return pair_force_of(scene)->strength.at(a * scene.materials.size() + b);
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

// The lowest fluid particle's y and the fluid's closest approach to a wall particle (the top
// row's nearest column, periodic in the spacing), reduced where the state lives, so no host
// copy of the state is made every step.
struct LowestFluid {
  Real y = 0, solid_distance = 0;
};

template <class MemorySpace>
struct LowestFluidY {
  Kokkos::View<const Real*, MemorySpace> y;
  Kokkos::View<const int*, MemorySpace> kind;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, Real& lowest) const {
    if (kind(i) == static_cast<int>(ParticleKind::fluid)) lowest = math::fmin(lowest, y(i));
  }
};

template <class MemorySpace>
struct NearestWallDistance {
  Kokkos::View<const Real*, MemorySpace> x, y;
  Kokkos::View<const int*, MemorySpace> kind;
  Real column_x, top_row, spacing;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, Real& nearest) const {
    if (kind(i) != static_cast<int>(ParticleKind::fluid)) return;
    const Real dx = math::remainder(x(i) - column_x, spacing);
    nearest = math::fmin(nearest, math::hypot(dx, y(i) - top_row));
  }
};

template <class ExecSpace>
LowestFluid lowest_fluid(const ParticleState<typename ExecSpace::memory_space>& s,
                         const SessileWall& wall, const Real spacing) {
  using Memory = typename ExecSpace::memory_space;
  const Kokkos::RangePolicy<ExecSpace> all(0, s.size());
  LowestFluid low;
  Kokkos::parallel_reduce("capsph::lowest_fluid", all, LowestFluidY<Memory>{s.y, s.kind},
                          Kokkos::Min<Real>(low.y));
  Kokkos::parallel_reduce(
      "capsph::nearest_wall_distance", all,
      NearestWallDistance<Memory>{s.x, s.y, s.kind, wall.column_x, wall.top_row, spacing},
      Kokkos::Min<Real>(low.solid_distance));
  return low;
}

// One sessile run from `start` at liquid-solid strength ratio * s_ll.
template <class ExecSpace>
SessileRun run_sessile(const Scene& base, const Pair& pair, Real ratio, ThetaBranch start,
                       const ThetaCalibrationSettings& settings, const ContactLineWindow& window) {
  Scene s = base;
  const std::size_t n = s.materials.size();
  const Real s_ll = strength_of(base, pair.liquid, pair.liquid);
  PairForce pf = *pair_force_of(base);
  pf.strength[pair.liquid * n + pair.solid] = ratio * s_ll;
  pf.strength[pair.solid * n + pair.liquid] = ratio * s_ll;
  const Real range = pf.range;
  set_pair_force(s, std::move(pf));
  s.end_time = settings.max_time;
  if (start == ThetaBranch::receding) {
    // A flat film of the same area: twice as wide, half as high (initial angle
    // 2 atan(2H/L) = 28 degrees for the 1 x 0.5 mm rectangle).
    Block& b = s.blocks[static_cast<std::size_t>(pair.block)];
    const Real cx = 0.5 * (b.min[0] + b.max[0]), w = b.max[0] - b.min[0], hgt = b.max[1] - b.min[1];
    b.min = {cx - w, b.min[1]};
    b.max = {cx + w, b.min[1] + 0.5 * hgt};
    if (b.min[0] - range < s.domain.xmin || b.max[0] + range > s.domain.xmax)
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
  run.min_solid_distance = 1e300;
  std::vector<Real> t, left, right, fitted, cap;
  std::size_t first = 0;  // first sample inside the steady window
  Real next = 0;
  while (true) {
    const LowestFluid low = lowest_fluid<ExecSpace>(sim.state(), wall, s.spacing);
    run.min_fluid_y = std::fmin(run.min_fluid_y, low.y);
    run.min_solid_distance = std::fmin(run.min_solid_distance, low.solid_distance);
    if (sim.time() >= next - 1e-12 * settings.sample_interval) {
      const SessileAngle a = measure_sessile_angle(sim.host_state(), s, wall, window);
      t.push_back(sim.time());
      left.push_back(a.left);
      right.push_back(a.right);
      fitted.push_back(a.fitted);
      cap.push_back(a.cap);
      next = sim.time() + settings.sample_interval;
      while (t[first] < sim.time() - settings.steady_window - 1e-12) ++first;
      if (sim.time() >= settings.steady_window - 1e-12 && t.size() - first >= 3) {
        const std::vector<Real> wt(t.begin() + first, t.end()),
            wa(fitted.begin() + first, fitted.end());
        const LineFit l = fit_line(wt, wa);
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

SessileWall find_sessile_wall(const ParticleState<Kokkos::HostSpace>& state, Real spacing) {
  SessileWall w;
  w.top_row = -1e300;
  for (std::size_t i = 0; i < state.size(); ++i)
    if (state.kind(i) == static_cast<int>(ParticleKind::solid) && state.y(i) > w.top_row) {
      w.top_row = state.y(i);
      w.column_x = state.x(i);
    }
  if (w.top_row == -1e300) bad_scene("the state has no solid particles");
  w.surface = w.top_row + 0.5 * spacing;
  return w;
}

SessileAngle measure_sessile_angle(const ParticleState<Kokkos::HostSpace>& state,
                                   const Scene& scene, const SessileWall& wall,
                                   const ContactLineWindow& window) {
  SessileAngle a;
  const Real L0 = scene.spacing, h = scene.smoothing_length();
  // Cap formula (docs/method.md 7): H from the highest particle, L from the lowest row.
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
  a.fitted = l.valid && r.valid ? 0.5 * (a.left + a.right)
             : l.valid          ? a.left
             : r.valid          ? a.right
                                : a.cap;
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
  const LineFit l = fit_line(ratios, c);
  if (!l.valid)
    throw std::invalid_argument("contact-angle fit: needs at least two distinct ratios");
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
  if (!(settings.sample_interval > 0) || !(settings.steady_window > 0) || !(settings.max_time > 0))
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
    cal.other =
        fit_theta(o, cal.ratios, o == ThetaBranch::advancing ? cal.advancing : cal.receding);
  }
  return cal;
}

#define CAPSPH_INSTANTIATE_THETA_CALIBRATION(Space)                      \
  template ThetaCalibration calibrate_contact_angle<Space>(const Scene&, \
                                                           const ThetaCalibrationSettings&);
CAPSPH_FOR_EACH_EXECUTION_SPACE(CAPSPH_INSTANTIATE_THETA_CALIBRATION)

Real ratio_for_contact_angle(const ThetaCalibration& cal, Real degrees, ThetaBranch branch) {
  const std::string where = (cal.file.empty() ? std::string("the calibration") : cal.file) + ": ";
  if (!cal.has(branch))
    throw std::invalid_argument(where + "contact_angle: the " + branch_name(branch) +
                                " branch was not calibrated (capsph calibrate --contact-angle "
                                "--branch " +
                                branch_name(branch) + " or both)");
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

}  // namespace capsph
