#include "scene/scene_description.hpp"

#include "core/toml_text.hpp"
#include "scene/pair_force.hpp"
#include "scene/scene_boundary.hpp"
#include "scene/scene_toml.hpp"
#include "scene/physics_term.hpp"
#include "smoothing/smoothing_kernel.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace capsph {

namespace {

std::string number(Real v) { return toml_shortest_float(v); }

std::string vec(const Vec2& v) { return "[" + number(v[0]) + ", " + number(v[1]) + "]"; }

std::string quoted(const std::string& s) { return toml_string(s); }

const char* boolean(bool b) { return b ? "true" : "false"; }

// A comment line; newlines in the text (an override value, a file name) stay in the comment.
std::string comment(const std::string& text) {
  std::string out = "# ";
  for (const char c : text) out += c == '\n' ? std::string("\n# ") : std::string(1, c);
  return out + "\n";
}

// The geometry and fill of a block; a circle file's circles are written out, so the
// description holds what ran and reads back without the file.
void describe_shape(std::ostream& o, const Block& b) {
  switch (b.shape) {
    case BlockShape::rectangle:
      o << "min = " << vec(b.min) << "  # m\n"
        << "max = " << vec(b.max) << "  # m\n";
      break;
    case BlockShape::disc:
      o << "center = " << vec(b.center) << "  # m\n"
        << "radius = " << number(b.radius) << "  # m\n";
      break;
    case BlockShape::polygon:
      o << "vertices = [";
      for (std::size_t i = 0; i < b.vertices.size(); ++i)
        o << (i ? ", " : "") << vec(b.vertices[i]);
      o << "]  # m, counter-clockwise\n";
      break;
    case BlockShape::circles:
      if (!b.circles_file.empty()) o << comment("circles read from " + b.circles_file);
      o << "circles = [  # [x, y, r] in m\n";
      for (const CircleShape& c : b.circles)
        o << "  [" << number(c.center[0]) << ", " << number(c.center[1]) << ", " << number(c.radius)
          << "],\n";
      o << "]\n";
      break;
  }
  // A rectangle's lattice fill is implied (and today's descriptions stay as they were).
  if (b.shape != BlockShape::rectangle || b.fill == BlockFill::conforming)
    o << "fill = " << quoted(b.fill == BlockFill::conforming ? "conforming" : "lattice") << "\n";
  if (b.layers > 0) o << "layers = " << b.layers << "\n";
  if (b.around_solids) o << "around_solids = true\n";
}

}  // namespace

std::string describe_scene(const Scene& s) {
  // A strength still asked for as an angle has no value to record (scene/scene.hpp).
  if (const PairForce* pf = pair_force_of(s); pf && !pf->uncalibrated.empty())
    throw std::logic_error("describe_scene: " + pf->uncalibrated.front().angle_where.key +
                           " is not calibrated yet (apply_scene_calibrations, "
                           "calibration/scene_calibration.hpp)");
  std::ostringstream o;
  o << "# Resolved scene parameters (SI units), defaults included.\n";
  o << comment("file: " + s.file);
  if (s.overrides.empty()) o << "# overrides: none\n";
  for (const auto& ov : s.overrides) o << comment("override: --set " + ov);

  o << "\n[scene]\nname = " << quoted(s.name) << "\n";

  o << "\n[domain]\n"
    << "min = " << vec({s.domain.xmin, s.domain.ymin}) << "  # m\n"
    << "max = " << vec({s.domain.xmax, s.domain.ymax}) << "  # m\n"
    << "periodic_x = " << boolean(s.periodic_x) << "\n"
    << "periodic_y = " << boolean(s.periodic_y) << "\n";

  o << "\n[discretisation]\n"
    << "spacing = " << number(s.spacing) << "  # m (L0)\n"
    << "h_over_spacing = " << number(s.h_over_spacing)
    << "  # h = " << detail::format_short(s.smoothing_length()) << " m\n"
    << "skin_over_spacing = " << number(s.skin_over_spacing) << "  # neighbour-list skin / L0\n"
    << "kernel = " << quoted(smoothing_kernel_name(s.kernel)) << "\n"
    << "precision = " << quoted(precision_name(s.precision)) << "\n";

  o << "\n[time]\n"
    << "end = " << number(s.end_time) << "  # s\n"
    << "dt = " << number(s.dt) << "  # s" << (s.dt == 0 ? " (0: adaptive)" : "") << "\n"
    << "safety = " << number(s.dt_safety) << "\n"
    << "max_steps = " << s.max_steps << (s.max_steps < 0 ? "  # no limit" : "") << "\n"
    << "relax_time = " << number(s.relax_time) << "  # s"
    << (s.relax_time == 0 ? " (no relaxation)" : "") << "\n"
    << "relax_damping = " << number(s.relax_damping) << "  # 1/s\n";

  o << "\n[physics]\n"
    << "gravity = " << vec(s.gravity) << "  # m/s^2\n"
    << "artificial_viscosity = { alpha = " << number(s.artificial_alpha)
    << ", beta = " << number(s.artificial_beta) << " }\n"
    << "laminar_viscosity = " << boolean(s.laminar_viscosity) << "\n"
    << "density_summation = " << quoted(s.density_from_fluid_only ? "fluid_only" : "all") << "\n"
    << "clamp_negative_pressure = " << boolean(s.clamp_negative_pressure) << "\n";

  o << "\n[boundary]\n"
    << "model = " << quoted(detail::wall_model_name(s.boundary.model)) << "\n"
    << "viscous = " << quoted(detail::wall_viscous_name(s.boundary.viscous)) << "\n";

  o << "\n[output]\n"
    << "snapshot_interval = " << number(s.snapshot_interval) << "  # s\n"
    << "series_interval = " << number(s.series_interval) << "  # s\n"
    << "checkpoint_interval = " << number(s.checkpoint_interval) << "  # s\n";

  for (const Material& m : s.materials)
    o << "\n[[material]]\n"
      << "name = " << quoted(m.name) << "\n"
      << "density = " << number(m.density) << "  # kg/m^3\n"
      << "viscosity = " << number(m.viscosity) << "  # Pa s\n"
      << "sound_speed = " << number(m.sound_speed) << "  # m/s\n"
      << "eos_exponent = " << number(m.eos_exponent) << "\n"
      << "background_pressure = " << number(m.background_pressure) << "  # Pa\n";

  auto material_name = [&s](int index) {
    return index >= 0 && static_cast<std::size_t>(index) < s.materials.size()
               ? s.materials[static_cast<std::size_t>(index)].name
               : std::string("?");
  };
  auto group_name = [&s](int index) {
    return index >= 0 && static_cast<std::size_t>(index) < s.groups.size()
               ? s.groups[static_cast<std::size_t>(index)]
               : std::string("?");
  };

  if (!s.groups.empty()) {
    std::vector<std::string> names;
    for (const auto& g : s.groups) names.push_back(g);
    o << "\n" << comment("motion groups: " + detail::join(names));
  }
  for (const Block& b : s.blocks) {
    static const char* const shapes[] = {"rectangle", "disc", "polygon", "circles"};
    o << "\n[[block]]\n"
      << "name = " << quoted(b.name) << "\n"
      << "shape = " << quoted(shapes[static_cast<int>(b.shape)]) << "\n"
      << "kind = " << quoted(b.kind == ParticleKind::solid ? "solid" : "fluid") << "\n"
      << "material = " << quoted(material_name(b.material)) << "\n";
    describe_shape(o, b);
    o << "velocity = " << vec(b.velocity) << "  # m/s\n";
    if (b.group >= 0) o << "group = " << quoted(group_name(b.group)) << "\n";
  }

  for (const Wall& w : s.walls) {
    std::vector<std::string> sides;
    if (w.left) sides.push_back("\"left\"");
    if (w.right) sides.push_back("\"right\"");
    if (w.bottom) sides.push_back("\"bottom\"");
    if (w.top) sides.push_back("\"top\"");
    o << "\n[[wall]]\n"
      << "name = " << quoted(w.name) << "\n"
      << "material = " << quoted(material_name(w.material)) << "\n"
      << "min = " << vec(w.min) << "  # m, inner (fluid-side) rectangle\n"
      << "max = " << vec(w.max) << "  # m\n"
      << "layers = " << w.layers << "  # thickness " << detail::format_short(w.layers * s.spacing)
      << " m\n"
      << "sides = [" << detail::join(sides) << "]\n";
    if (w.group >= 0) o << "group = " << quoted(group_name(w.group)) << "\n";
  }

  for (const auto& term : s.terms) o << "\n[" << term->table() << "]\n" << term->describe();

  for (const LiquidRegionProbe& p : s.liquid_region_probes) {
    o << "\n[[liquid_region]]\n"
      << "name = " << quoted(p.name) << "\n"
      << "min = " << vec(p.min) << "  # m\n"
      << "max = " << vec(p.max) << "  # m\n";
    if (p.front_axis >= 0)
      o << "front = "
        << quoted(std::string(p.front_sign > 0 ? "+" : "-") + (p.front_axis == 0 ? "x" : "y"))
        << "\n";
  }

  for (const Motion& m : s.motions)
    o << "\n[[motion]]\n"
      << "group = " << quoted(m.group) << "\n"
      << "velocity = " << vec(m.velocity) << "  # m/s\n"
      << "start = " << number(m.start) << "  # s\n"
      << "stop = " << number(m.stop) << "  # s" << (m.stop >= 1e300 ? " (never)" : "") << "\n"
      << "ramp = " << number(m.ramp) << "  # s\n";
  return o.str();
}

std::vector<std::string> parameter_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line, table;
  while (std::getline(in, line)) {
    const std::size_t comment = line.find("  #");
    if (comment != std::string::npos) line.erase(comment);
    if (line.empty()) continue;
    if (line[0] == '[') table = line;
    lines.push_back(line[0] == '[' ? line : table + " " + line);
  }
  return lines;
}

}  // namespace capsph
