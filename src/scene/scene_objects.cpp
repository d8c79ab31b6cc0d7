#include "scene/scene_objects.hpp"
#include "scene/physics_table.hpp"

#include "scene/scene_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace capsph::detail {

namespace {

// Names must be unique within a family (materials; blocks and walls together, since messages
// and outputs refer to both by name).
class NameRegistry {
 public:
  explicit NameRegistry(const char* family) : family_(family) {}
  void add(const Table& t, const std::string& name) {
    const auto it = lines_.find(name);
    if (it != lines_.end())
      t.fail("name",
             "duplicate " + family_ + " name '" + name + "' (already used by " + it->second + ")");
    const int line = t.where().line;
    lines_.emplace(name, t.path() + (line > 0 ? " on line " + std::to_string(line) : ""));
  }

 private:
  std::string family_;
  std::map<std::string, std::string> lines_;
};

int find_material(const Table& t, const Scene& scene) {
  const std::string name = t.string("material");
  std::vector<std::string> names;
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    if (scene.materials[i].name == name) return static_cast<int>(i);
    names.push_back(scene.materials[i].name);
  }
  std::string what = "unknown material '" + name + "'; the [[material]] tables define " +
                     (names.empty() ? std::string("none") : join(names));
  const std::string suggestion = closest_word(name, names);
  if (!suggestion.empty()) what += "; did you mean '" + suggestion + "'?";
  t.fail("material", what);
}

int group_index(Scene& scene, const std::string& name) {
  const auto it = std::find(scene.groups.begin(), scene.groups.end(), name);
  if (it != scene.groups.end()) return static_cast<int>(it - scene.groups.begin());
  scene.groups.push_back(name);
  return static_cast<int>(scene.groups.size() - 1);
}

void read_materials(const Table& top, Scene& scene) {
  NameRegistry names("material");
  for (const Table& t : top.tables("material", "[[material]]",
                                   {"name", "density", "viscosity", "sound_speed", "eos_exponent",
                                    "background_pressure"})) {
    Material m;
    m.name = t.string("name");
    names.add(t, m.name);
    m.density = t.real("density", Range::positive(), "kg/m^3");
    m.viscosity = t.real("viscosity", Range::non_negative(), "Pa s", 0);
    m.sound_speed = t.real("sound_speed", Range::positive(), "m/s");
    m.eos_exponent = t.real("eos_exponent", Range::closed(1, 10), "", 7);
    m.background_pressure = t.real("background_pressure", Range::non_negative(), "Pa", 0);
    scene.materials.push_back(m);
  }
  if (scene.materials.empty())
    top.fail("material", "the scene defines no [[material]]; every block and wall needs one");
}

void read_blocks(const Table& top, Scene& scene, NameRegistry& names) {
  std::vector<std::string> keys = {"name", "shape", "kind", "material"};
  keys.insert(keys.end(), block_shape_keys().begin(), block_shape_keys().end());
  keys.insert(keys.end(), {"velocity", "group"});
  for (const Table& t : top.tables("block", "[[block]]", keys)) {
    Block b;
    b.where = t.where();
    b.name = t.string("name");
    names.add(t, b.name);
    b.kind = t.choice("kind", {"fluid", "solid"}, "fluid") == "solid" ? ParticleKind::solid
                                                                      : ParticleKind::fluid;
    b.material = find_material(t, scene);
    read_block_shape(t, scene, b);

    b.velocity = t.vec2("velocity", "m/s", Vec2{0, 0});
    if (b.kind == ParticleKind::solid && (b.velocity[0] != 0 || b.velocity[1] != 0))
      t.fail("velocity",
             "a solid block moves only by its group's [[motion]]: give it "
             "group = \"...\" and a [[motion]] instead of a velocity");
    if (t.has("group")) {
      if (b.kind != ParticleKind::solid)
        t.fail("group",
               "only solid blocks (kind = \"solid\") and walls belong to a motion "
               "group; fluid particles move freely");
      b.group = group_index(scene, t.string("group"));
    }
    scene.blocks.push_back(b);
  }
  if (std::none_of(scene.blocks.begin(), scene.blocks.end(),
                   [](const Block& b) { return b.kind == ParticleKind::fluid; }))
    top.fail("block", "the scene has no fluid: add a [[block]] (kind = \"fluid\" is the default)");
}

void read_walls(const Table& top, Scene& scene, NameRegistry& names) {
  for (const Table& t :
       top.tables("wall", "[[wall]]",
                  {"name", "material", "min", "max", "layers", "thickness", "sides", "group"})) {
    Wall w;
    w.where = t.where();
    w.name = t.string("name");
    names.add(t, w.name);
    w.material = find_material(t, scene);
    w.min = t.vec2("min", "m");
    w.max = t.vec2("max", "m");
    if (!(w.max[0] > w.min[0]) || !(w.max[1] > w.min[1]))
      t.fail("max",
             "expected max > min in both x and y (the inner, fluid-side rectangle), got "
             "min " +
                 vec_text(w.min) + " and max " + vec_text(w.max));
    if (t.has("layers") && t.has("thickness"))
      t.fail("thickness",
             "give either layers or thickness, not both (thickness is converted to "
             "layers = round(thickness/spacing))");
    if (t.has("thickness")) {
      const Real thickness = t.real("thickness", Range::positive(), "m");
      const Real layers = std::round(thickness / scene.spacing);
      if (layers < 1)
        t.fail("thickness", "a thickness of " + format_real(thickness) +
                                " m is less than half the spacing (" + format_real(scene.spacing) +
                                " m): it rounds to 0 layers");
      if (layers > 1000) t.fail("thickness", "expected at most 1000 layers of the spacing");
      w.layers = static_cast<int>(layers);
    } else {
      w.layers = static_cast<int>(t.integer("layers", 1, 1000, "an integer in [1, 1000]", 3));
    }
    const auto sides = t.choices("sides", {"left", "right", "bottom", "top"});
    if (sides.empty())
      t.fail("sides", "expected at least one of \"left\", \"right\", \"bottom\", \"top\"");
    for (const auto& s : sides) {
      (s == "left" ? w.left : s == "right" ? w.right : s == "bottom" ? w.bottom : w.top) = true;
      const bool across_x = (s == "left" || s == "right") && scene.periodic_x;
      const bool across_y = (s == "bottom" || s == "top") && scene.periodic_y;
      if (across_x || across_y)
        t.fail("sides", std::string("the domain is periodic in ") + (across_x ? "x" : "y") +
                            " (domain.periodic_" + (across_x ? "x" : "y") +
                            " = true), so a wall cannot close side \"" + s + "\"");
    }
    const Real thick = w.layers * scene.spacing;
    const Real x0 = w.min[0] - (w.left ? thick : 0), x1 = w.max[0] + (w.right ? thick : 0);
    const Real y0 = w.min[1] - (w.bottom ? thick : 0), y1 = w.max[1] + (w.top ? thick : 0);
    if (!inside_domain(scene, x0, y0, x1, y1)) {
      const bool low_side_out = !inside_domain(scene, x0, y0, x0, y0);
      t.fail(low_side_out ? "min" : "max",
             "wall '" + w.name + "' (" + std::to_string(w.layers) + " layers of " +
                 format_real(scene.spacing) + " m) reaches " + box_text(x0, y0, x1, y1) +
                 ", outside the domain " + domain_text(scene) +
                 "; enlarge the domain by layers x spacing on the walled sides");
    }
    if (t.has("group")) w.group = group_index(scene, t.string("group"));
    scene.walls.push_back(w);
  }
}

void read_motions(const Table& top, Scene& scene) {
  std::map<std::string, int> motion_line;
  for (const Table& t :
       top.tables("motion", "[[motion]]", {"group", "velocity", "start", "stop", "ramp"})) {
    Motion m;
    m.where = t.where();
    m.group = t.string("group");
    if (std::find(scene.groups.begin(), scene.groups.end(), m.group) == scene.groups.end()) {
      std::string what = "unknown group '" + m.group + "'; ";
      what += scene.groups.empty()
                  ? std::string("no solid block or wall names a group (key 'group')")
                  : "the groups named by solid blocks and walls are " + join(scene.groups);
      const std::string suggestion = closest_word(m.group, scene.groups);
      if (!suggestion.empty()) what += "; did you mean '" + suggestion + "'?";
      t.fail("group", what);
    }
    if (motion_line.count(m.group))
      t.fail("group", "group '" + m.group + "' already has a [[motion]] (line " +
                          std::to_string(motion_line[m.group]) + ")");
    motion_line[m.group] = m.where.line;
    m.velocity = t.vec2("velocity", "m/s");
    m.start = t.real("start", Range::non_negative(), "s", 0);
    m.stop = t.real("stop", Range::positive().or_infinite(), "s", 1e300);
    if (!(m.stop > m.start))
      t.fail("stop", "expected stop > start, got start = " + format_real(m.start) +
                         " s and stop = " + format_real(m.stop) + " s");
    m.ramp = t.real("ramp", Range::non_negative(), "s", 0);
    if (m.ramp > m.stop - m.start)
      t.fail("ramp", "the ramp (" + format_real(m.ramp) +
                         " s) is longer than the motion (stop - "
                         "start = " +
                         format_real(m.stop - m.start) + " s)");
    scene.motions.push_back(m);
  }
}

// Laminar (Morris) viscosity with every fluid inviscid is almost surely a mistake.
void check_viscosity(const Table& top, const Scene& scene) {
  if (!scene.laminar_viscosity) return;
  for (const Block& b : scene.blocks)
    if (b.kind == ParticleKind::fluid &&
        scene.materials[static_cast<std::size_t>(b.material)].viscosity > 0)
      return;
  const Table physics = physics_table(top);
  physics.fail("laminar_viscosity",
               "laminar viscosity is on but no fluid block's material has a viscosity > 0 "
               "(material.<name>.viscosity, Pa s)");
}

}  // namespace

void read_objects(const Table& top, Scene& scene) {
  read_materials(top, scene);
  NameRegistry names("block/wall");
  read_blocks(top, scene, names);
  read_walls(top, scene, names);
  read_motions(top, scene);
  check_viscosity(top, scene);
}

}  // namespace capsph::detail
