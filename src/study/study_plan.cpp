#include "study/study_plan.hpp"

#include "output/run_record.hpp"
#include "scene/scene_reader.hpp"

#include <cmath>
#include <cstdio>

namespace capsph {

namespace {

[[noreturn]] void fail(const StudyConfig& c, const std::string& key, const std::string& what) {
  throw make_scene_error(SourceLocation{c.file, 0, "study." + key}, what);
}

// Speeds in names: 3 significant digits ("v0.002", "v2e-05") are unique for any sensible list;
// a clash is reported rather than silently sharing a directory.
std::string speed_label(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "v%.3g", v);
  return text;
}

StudyRun make_run(const StudyConfig& c, StudyDirection d, bool interfacial, double speed,
                  double travel, bool quasi_static, bool scene_has_interfacial) {
  StudyRun r;
  r.direction = d;
  r.interfacial = interfacial;
  r.quasi_static = quasi_static;
  r.speed = speed;
  r.motion_start = c.relax;
  const double move = std::fmin(travel / speed + 0.5 * c.ramp, c.max_move_time);
  r.motion_stop = c.relax + std::fmax(move, c.ramp);
  r.end = r.motion_stop + (quasi_static ? c.quasi_static.hold : 0.0);
  r.name = std::string(direction_name(d)) + (interfacial ? "_eta_" : "_noeta_") +
           (quasi_static ? std::string("quasi_static") : speed_label(speed));
  const double vy = d == StudyDirection::advancing ? speed : -speed;
  const std::string m = "motion[" + std::to_string(c.motion) + "].";
  r.overrides = {
      m + "velocity=[0.0, " + toml_float(vy) + "]",
      m + "start=" + toml_float(r.motion_start),
      m + "ramp=" + toml_float(c.ramp),
      m + "stop=" + toml_float(r.motion_stop),
      "time.end=" + toml_float(r.end),
  };
  // Switching the table off removes the force's loop entirely (not just eta = 0). A scene
  // without the table has no force to switch off (and an added table would lack eta, cutoff).
  if (scene_has_interfacial)
    r.overrides.push_back(std::string("interfacial_viscosity.enabled=") +
                          (interfacial ? "true" : "false"));
  return r;
}

}  // namespace

std::vector<StudyRun> plan_study(const StudyConfig& c) {
  const Scene scene = read_scene(c.scene);
  if (static_cast<std::size_t>(c.motion) >= scene.motions.size())
    fail(c, "motion", "expected an index into the " + std::to_string(scene.motions.size()) +
                          " [[motion]] table(s) of " + c.scene + ", got " +
                          std::to_string(c.motion));
  for (const std::string& p : c.probes) {
    bool found = false;
    std::string names;
    for (const ContactAngleProbe& probe : scene.contact_angle_probes) {
      found = found || probe.name == p;
      names += (names.empty() ? "" : ", ") + probe.name;
    }
    if (!found)
      fail(c, "probes", "no [[contact_angle]] probe named '" + p + "' in " + c.scene +
                            " (probes: " + (names.empty() ? std::string("none") : names) + ")");
  }
  // The cutoff is required and positive whenever the table is present.
  if (scene.interfacial.cutoff <= 0)
    for (bool with : c.interfacial)
      if (with)
        fail(c, "interfacial", "runs with the interfacial viscous force need an "
                               "[interfacial_viscosity] table in " + c.scene);
  if (scene.relax_time > c.relax)
    fail(c, "relax", "the scene damps velocities until time.relax_time = " +
                         toml_float(scene.relax_time) + " s, after the substrate starts moving at "
                         "relax = " + toml_float(c.relax) + " s");

  const bool has_interfacial = scene.interfacial.cutoff > 0;
  std::vector<StudyRun> runs;
  for (StudyDirection d : c.directions)
    for (bool with : c.interfacial) {
      if (c.quasi_static.enabled)
        runs.push_back(make_run(c, d, with, c.quasi_static.speed, c.quasi_static.travel, true,
                                has_interfacial));
      for (double v : c.speeds) runs.push_back(make_run(c, d, with, v, c.travel, false, has_interfacial));
    }
  for (std::size_t i = 0; i < runs.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (runs[i].name == runs[j].name)
        fail(c, "speeds", "two runs would share the directory name '" + runs[i].name +
                              "': make the speeds differ in their first 3 significant digits");
  return runs;
}

StudyRun plan_relaxation(const StudyConfig& c) {
  StudyRun r;
  r.name = "relax";
  r.motion_start = r.motion_stop = r.end = c.relax;
  const std::string m = "motion[" + std::to_string(c.motion) + "].";
  r.overrides = {m + "velocity=[0.0, 0.0]", "time.end=" + toml_float(c.relax)};
  return r;
}

}  // namespace capsph
