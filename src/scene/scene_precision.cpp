#include "scene/scene_precision.hpp"

#include "core/time_step.hpp"
#include "scene/scene_reader.hpp"
#include "scene/scene_toml.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace capsph::detail {
namespace {

// Distance from |x| to the next float up: the resolution of a float coordinate near x.
Real float_spacing(const Real x) {
  const float f = static_cast<float>(std::fabs(x));
  return Real(std::nextafter(f, HUGE_VALF)) - Real(f);
}

// An upper bound of every time step the run takes (see the header): the solver's acoustic
// limit, which every adaptive step respects.
Real largest_step(const Scene& scene) {
  if (scene.dt > 0) return scene.dt;
  TimeStepInputs in;
  in.h = scene.smoothing_length();
  for (const Material& m : scene.materials)
    in.max_sound_speed = std::max(in.max_sound_speed, m.sound_speed);
  return scene.dt_safety * time_step_limits(in).acoustic;
}

}  // namespace

void check_precision_resolves_motions(const Scene& scene) {
  if (scene.precision != Precision::float_ || scene.motions.empty()) return;
  const Box& d = scene.domain;
  const Real extent =
      std::max({std::fabs(d.xmin), std::fabs(d.xmax), std::fabs(d.ymin), std::fabs(d.ymax)});
  const Real spacing = float_spacing(extent);
  const Real dt = largest_step(scene);
  for (const Motion& m : scene.motions) {
    const Real speed = std::hypot(m.velocity[0], m.velocity[1]);
    if (speed == 0) continue;
    const Real step = speed * dt;
    if (0.5 * spacing <= float_motion_tolerance * step) continue;
    throw make_scene_error(
        m.where,
        "discretisation.precision = \"float\" cannot move group '" + m.group + "' at " +
            format_real(speed) + " m/s: its displacement per step is at most " +
            format_short(step) + " m (dt <= " + format_short(dt) + " s), while float " +
            "coordinates up to " + format_real(extent) + " m are " + format_short(spacing) +
            " m apart, so rounding would change each step by up to " +
            format_short(50 * spacing / step) + " % (accepted: " +
            format_short(100 * float_motion_tolerance) + " %). Use precision = \"mixed\" " +
            "(double positions, float pair sums) or \"double\"");
  }
}

}  // namespace capsph::detail
