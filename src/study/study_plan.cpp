#include "study/study_plan.hpp"

#include "output/run_record.hpp"
#include "scene/scene_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace capsph {

namespace {

[[noreturn]] void fail(const StudyConfig& c, const std::string& key, const std::string& what) {
  throw make_scene_error(SourceLocation{c.file, 0, "study." + key}, what);
}

// A number for a message, in 4 significant digits.
std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

// Speeds in names: 3 significant digits ("v0.002", "v2e-05") are unique for any sensible list;
// a clash is reported rather than silently sharing a directory.
std::string speed_label(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "v%.3g", v);
  return text;
}

// The moving phase of a run at `speed`: its travel at full speed plus half the ramp (the
// quasi-static runs and the rest branches move `travel`, the speed runs `speed_travel`).
double moving_time(const StudyConfig& c, double speed, bool quasi_static) {
  const double travel = quasi_static ? c.travel : c.speed_travel;
  return std::fmax(travel / speed + 0.5 * c.ramp, c.ramp);
}

StudyRun make_run(const StudyConfig& c, StudyDirection d, bool interfacial, double speed,
                  bool quasi_static, bool scene_has_interfacial) {
  StudyRun r;
  r.direction = d;
  r.interfacial = interfacial;
  r.quasi_static = quasi_static;
  r.speed = speed;
  r.motion_start = c.relax;
  r.motion_stop = c.relax + moving_time(c, speed, quasi_static);
  r.end = r.motion_stop + (quasi_static ? c.quasi_static.hold : 0.0);
  r.name = std::string(direction_name(d)) + (interfacial ? "_eta_" : "_noeta_") +
           (quasi_static ? std::string("quasi_static") : speed_label(speed));
  const double vy = d == StudyDirection::advancing ? speed : -speed;
  const std::string m = "motion[" + std::to_string(c.motion) + "].";
  r.overrides = c.set;
  r.overrides.insert(r.overrides.end(), {
                                            m + "velocity=[0.0, " + toml_float(vy) + "]",
                                            m + "start=" + toml_float(r.motion_start),
                                            m + "ramp=" + toml_float(c.ramp),
                                            m + "stop=" + toml_float(r.motion_stop),
                                            "time.end=" + toml_float(r.end),
                                        });
  // Switching the table off removes the force's loop entirely (not just eta = 0). A scene
  // without the table has no force to switch off (and an added table would lack eta, cutoff).
  if (scene_has_interfacial)
    r.overrides.push_back(std::string("interfacial_viscosity.enabled=") +
                          (interfacial ? "true" : "false"));
  return r;
}

// Whole stick-slip periods for the theta_d window (StudyRun::lattice_period).
void set_lattice_window(const StudyConfig& c, double spacing, StudyRun& r) {
  if (r.rest || !(r.speed > 0) || !(spacing > 0)) return;
  const double period = spacing / r.speed;
  const double constant_part = moving_time(c, r.speed, r.quasi_static) - c.ramp;
  const int fit = static_cast<int>(std::floor(constant_part / period + 1e-9));
  int periods = std::max(2, static_cast<int>(std::ceil(c.window / period - 1e-9)));
  // A period is one lattice spacing of travel, so the halves are half_travel periods each.
  if (c.steady_test == SteadyTest::halves && 2 * c.steady_half_travel <= fit) {
    periods = 2 * c.steady_half_travel;
    r.judged_by_halves = true;
  }
  if (periods > fit) periods = fit;
  if (periods < 2) return;
  r.lattice_period = period;
  r.window_periods = periods;
}

}  // namespace

std::vector<StudyRun> plan_study(const StudyConfig& c) {
  const Scene scene = read_scene(c.scene, c.set);
  if (static_cast<std::size_t>(c.motion) >= scene.motions.size())
    fail(c, "motion",
         "expected an index into the " + std::to_string(scene.motions.size()) +
             " [[motion]] table(s) of " + c.scene + ", got " + std::to_string(c.motion));
  for (const std::string& p : c.probes) {
    bool found = false;
    std::string names;
    for (const ContactAngleProbe& probe : scene.contact_angle_probes) {
      found = found || probe.name == p;
      names += (names.empty() ? "" : ", ") + probe.name;
    }
    if (!found)
      fail(c, "probes",
           "no [[contact_angle]] probe named '" + p + "' in " + c.scene +
               " (probes: " + (names.empty() ? std::string("none") : names) + ")");
  }
  if (!scene.has_table("interfacial_viscosity"))
    for (bool with : c.interfacial)
      if (with)
        fail(c, "interfacial",
             "runs with the interfacial viscous force need an "
             "[interfacial_viscosity] table in " +
                 c.scene);
  if (scene.relax_time > c.relax)
    fail(c, "relax",
         "the scene damps velocities until time.relax_time = " + toml_float(scene.relax_time) +
             " s, after the substrate starts moving at "
             "relax = " +
             toml_float(c.relax) + " s");

  double half_width = 0;
  if (!c.slip_probe.empty()) {
    bool found = false;
    for (const VelocityProfileProbe& p : scene.velocity_profile_probes)
      if (p.name == c.slip_probe) {
        found = true;
        half_width = 0.5 * (p.face_hi - p.face_lo);
      }
    if (!found)
      fail(c, "slip_probe",
           "no [[velocity_profile]] probe named '" + c.slip_probe + "' in " + c.scene);
  }
  // Every window must fit the phase it averages: the relaxation, the constant-speed part of the
  // shortest move, the hold.
  double shortest_move = 1e300;
  for (double v : c.speeds) shortest_move = std::fmin(shortest_move, moving_time(c, v, false));
  if (c.quasi_static.enabled)
    shortest_move = std::fmin(shortest_move, moving_time(c, c.quasi_static.speed, true));
  const double shortest = std::fmin(c.relax, shortest_move - c.ramp);
  if (c.window > shortest || (c.quasi_static.enabled && c.window > c.quasi_static.hold))
    fail(c, "window",
         "expected a window (" + toml_float(c.window) +
             " s) no longer than the "
             "relaxation, the constant-speed part of the shortest move (" +
             toml_float(shortest_move - c.ramp) + " s) and the hold");

  const bool has_interfacial = scene.has_table("interfacial_viscosity");
  std::vector<StudyRun> runs;
  for (StudyDirection d : c.directions)
    for (bool with : c.interfacial) {
      if (c.quasi_static.enabled)
        runs.push_back(make_run(c, d, with, c.quasi_static.speed, true, has_interfacial));
      for (double v : c.speeds) runs.push_back(make_run(c, d, with, v, false, has_interfacial));
    }
  // The rest branches: the substrate still for as long as a quasi-static run lasts; one per
  // interfacial setting, or one with the first setting for all.
  if (c.quasi_static.enabled)
    for (bool with : c.interfacial) {
      if (c.quasi_static.one_rest_branch && with != c.interfacial.front()) continue;
      StudyRun r =
          make_run(c, c.directions.front(), with, c.quasi_static.speed, true, has_interfacial);
      r.quasi_static = false;
      r.rest = true;
      r.speed = 0;
      r.motion_stop = r.motion_start;
      r.name = std::string("rest") + (with ? "_eta" : "_noeta");
      r.overrides[c.set.size()] = "motion[" + std::to_string(c.motion) + "].velocity=[0.0, 0.0]";
      runs.push_back(r);
    }
  for (StudyRun& r : runs) {
    r.slip_half_width = half_width;
    set_lattice_window(c, scene.spacing, r);
  }
  for (std::size_t i = 0; i < runs.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (runs[i].name == runs[j].name)
        fail(c, "speeds",
             "two runs would share the directory name '" + runs[i].name +
                 "': make the speeds differ in their first 3 significant digits");
  return runs;
}

std::vector<std::string> study_protocol_warnings(const StudyConfig& c) {
  const Scene scene = read_scene(c.scene, c.set);
  std::vector<std::string> out;
  if (c.travel < min_travel_spacings * scene.spacing * (1 - 1e-9))
    out.push_back("study.travel = " + short_number(c.travel) + " m is under " +
                  short_number(min_travel_spacings) + " lattice spacings (" +
                  short_number(min_travel_spacings * scene.spacing) +
                  " m): pinning on the solid lattice cannot show");
  if (!c.quasi_static.enabled)
    out.push_back(
        "no [study.quasi_static]: theta_s is the relaxed angle, and no hysteresis is "
        "measured");
  else if (c.quasi_static.speed > max_quasi_static_speed)
    out.push_back("study.quasi_static.speed = " + short_number(c.quasi_static.speed) +
                  " m/s is above " + short_number(max_quasi_static_speed) +
                  " m/s: the angle after that move is not a quasi-static one");
  double lo = 1e300, hi = 0;
  for (double v : c.speeds) {
    lo = std::fmin(lo, v);
    hi = std::fmax(hi, v);
  }
  if (c.quasi_static.enabled) lo = std::fmin(lo, c.quasi_static.speed);
  if (hi < 100 * lo * (1 - 1e-9))
    out.push_back("the speeds span " + short_number(std::log10(hi / lo)) + " decades (" +
                  short_number(lo) + "-" + short_number(hi) +
                  " m/s): B is fitted from less than two decades of Ca");
  return out;
}

StudyRun plan_relaxation(const StudyConfig& c) {
  // The study's own overrides too: they may change the physics of the rest state.
  StudyRun r;
  r.name = "relax";
  r.motion_start = r.motion_stop = r.end = c.relax;
  const std::string m = "motion[" + std::to_string(c.motion) + "].";
  r.overrides = c.set;
  r.overrides.insert(r.overrides.end(),
                     {m + "velocity=[0.0, 0.0]", "time.end=" + toml_float(c.relax)});
  return r;
}

}  // namespace capsph
