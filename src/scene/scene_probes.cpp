#include "scene/scene_probes.hpp"

#include <cctype>
#include <cmath>
#include <set>

namespace capsph::detail {

namespace {

// A probe's name becomes part of CSV column names: keep it to letters, digits and '_'.
bool column_safe(const std::string& name) {
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return !name.empty();
}

Vec2 unit_vector(const Table& t, const std::string& key) {
  const Vec2 v = t.vec2(key, "");
  const Real length = std::hypot(v[0], v[1]);
  if (!(length > 0)) t.fail(key, "expected a non-zero direction [x, y], got [0, 0]");
  return {v[0] / length, v[1] / length};
}

// A probe's name: column-safe and unique within its family.
std::string probe_name(const Table& t, std::set<std::string>& names, const char* family) {
  const std::string name = t.string("name");
  if (!column_safe(name))
    t.fail("name",
           "expected letters, digits and '_' only (the name is part of the time "
           "series' column names), got '" +
               name + "'");
  if (!names.insert(name).second)
    t.fail("name", std::string("another ") + family + " probe is already named '" + name + "'");
  return name;
}

}  // namespace

void read_contact_angle_probes(const Table& top, Scene& scene) {
  std::set<std::string> names;
  const Real h = scene.smoothing_length();
  for (const Table& t :
       top.tables("contact_angle", "[[contact_angle]]",
                  {"name", "wall_point", "wall_normal", "liquid_direction", "window"})) {
    ContactAngleProbe p;
    p.where = t.where();
    p.name = probe_name(t, names, "[[contact_angle]]");
    p.wall_point = t.vec2("wall_point", "m");
    p.wall_normal = unit_vector(t, "wall_normal");
    p.liquid_direction = unit_vector(t, "liquid_direction");
    const Real along =
        p.wall_normal[0] * p.liquid_direction[0] + p.wall_normal[1] * p.liquid_direction[1];
    if (std::fabs(along) > 1e-6)
      t.fail("liquid_direction",
             "expected a direction along the wall (perpendicular to "
             "wall_normal), got one at cos = " +
                 format_real(along) + " to the normal");
    // Default window [2h, 8h]: closer than 2h the missing neighbours beyond the wall bend the
    // level set (tests/analysis/test_contact_angle.cpp measures it).
    const Vec2 window = t.vec2("window", "m", Vec2{2 * h, 8 * h});
    if (!(window[0] >= 0) || !(window[1] > window[0]))
      t.fail("window", "expected [near, far] with 0 <= near < far (m from the wall), got [" +
                           format_real(window[0]) + ", " + format_real(window[1]) + "]");
    p.near = window[0];
    p.far = window[1];
    scene.contact_angle_probes.push_back(p);
  }
}

void read_liquid_region_probes(const Table& top, Scene& scene) {
  std::set<std::string> names;
  const Box& d = scene.domain;
  const Real tol = 1e-6 * scene.spacing;
  for (const Table& t :
       top.tables("liquid_region", "[[liquid_region]]", {"name", "min", "max", "front"})) {
    LiquidRegionProbe p;
    p.where = t.where();
    p.name = probe_name(t, names, "[[liquid_region]]");
    p.min = t.vec2("min", "m");
    p.max = t.vec2("max", "m");
    if (!(p.max[0] > p.min[0]) || !(p.max[1] > p.min[1]))
      t.fail("max", "expected max > min in both x and y, got min [" + format_real(p.min[0]) + ", " +
                        format_real(p.min[1]) + "] and max [" + format_real(p.max[0]) + ", " +
                        format_real(p.max[1]) + "]");
    for (const char* key : {"min", "max"}) {
      const Vec2& v = key[1] == 'i' ? p.min : p.max;
      if (v[0] < d.xmin - tol || v[0] > d.xmax + tol || v[1] < d.ymin - tol || v[1] > d.ymax + tol)
        t.fail(key, "the region must lie inside the domain [" + format_real(d.xmin) + ", " +
                        format_real(d.xmax) + "] x [" + format_real(d.ymin) + ", " +
                        format_real(d.ymax) + "]");
    }
    if (t.has("front")) {
      const std::string front = t.choice("front", {"+x", "-x", "+y", "-y"}, "+y");
      p.front_axis = front[1] == 'x' ? 0 : 1;
      p.front_sign = front[0] == '+' ? 1 : -1;
    }
    scene.liquid_region_probes.push_back(p);
  }
}

void read_velocity_profile_probes(const Table& top, Scene& scene) {
  std::set<std::string> names;
  for (const Table& t : top.tables("velocity_profile", "[[velocity_profile]]",
                                   {"name", "across", "faces", "band"})) {
    VelocityProfileProbe p;
    p.where = t.where();
    p.name = probe_name(t, names, "[[velocity_profile]]");
    p.across = t.choice("across", {"x", "y"}, "x") == "y" ? 1 : 0;
    const Vec2 faces = t.vec2("faces", "m"), band = t.vec2("band", "m");
    if (!(faces[1] > faces[0]))
      t.fail("faces", "expected [lo, hi] with lo < hi (the two wall faces, m), got [" +
                          format_real(faces[0]) + ", " + format_real(faces[1]) + "]");
    if (!(band[1] > band[0]))
      t.fail("band", "expected [lo, hi] with lo < hi (m along the channel), got [" +
                         format_real(band[0]) + ", " + format_real(band[1]) + "]");
    p.face_lo = faces[0];
    p.face_hi = faces[1];
    p.band_lo = band[0];
    p.band_hi = band[1];
    scene.velocity_profile_probes.push_back(p);
  }
}

}  // namespace capsph::detail
