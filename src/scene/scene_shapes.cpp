#include "scene/scene_shapes.hpp"

#include "scene/circle_file.hpp"
#include "scene/shape_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace capsph::detail {

namespace {

constexpr Real pi = 3.14159265358979323846;

// The keys of each shape, for the message when a block mixes them.
struct ShapeKeys {
  const char* shape;
  std::vector<std::string> keys;
  const char* words;
};
const std::vector<ShapeKeys>& shape_keys() {
  static const std::vector<ShapeKeys> all = {
      {"rectangle", {"min", "max"}, "min and max"},
      {"disc", {"center", "radius"}, "center and radius"},
      {"polygon", {"vertices"}, "vertices"},
      {"circles", {"circles", "file"}, "circles or file"},
  };
  return all;
}

void refuse_other_shapes(const Table& t, const std::string& shape) {
  const ShapeKeys* mine = nullptr;
  for (const auto& s : shape_keys())
    if (s.shape == shape) mine = &s;
  for (const auto& other : shape_keys()) {
    if (other.shape == shape) continue;
    for (const auto& key : other.keys)
      if (t.has(key))
        t.fail(key, std::string("only ") + other.shape + " blocks take " + other.words + "; a " +
                        shape + " (shape = \"" + shape + "\") takes " + mine->words);
  }
}

const toml::value& array_of(const Table& t, const std::string& key, const std::string& expected) {
  const toml::value* v = t.find(key);
  if (!v) t.fail(key, "missing required key in [[block]]; expected " + expected);
  if (!v->is_array()) t.fail(key, "expected " + expected + ", got " + describe_value(*v));
  return *v;
}

bool is_number(const toml::value& v) { return v.is_integer() || v.is_floating(); }
Real number(const toml::value& v) {
  return v.is_integer() ? static_cast<Real>(v.as_integer()) : v.as_floating();
}

// Element `index` of `key` as `size` finite numbers, or a failure at the element's line.
std::vector<Real> numbers_of(const Table& t, const std::string& key, const toml::value& element,
                             std::size_t index, std::size_t size, const std::string& expected) {
  const std::string where = "element " + std::to_string(index) + " ";
  if (!element.is_array() || element.as_array().size() != size)
    fail(t.context(), &element, t.key_path(key),
         where + "is " + describe_value(element) + "; expected " + expected);
  std::vector<Real> out;
  for (const auto& e : element.as_array()) {
    if (!is_number(e) || !std::isfinite(number(e)))
      fail(t.context(), &element, t.key_path(key),
           where + "holds " + describe_value(e) + "; expected " + expected);
    out.push_back(number(e));
  }
  return out;
}

void read_rectangle(const Table& t, const Scene& scene, Block& b) {
  b.min = t.vec2("min", "m");
  b.max = t.vec2("max", "m");
  if (!(b.max[0] > b.min[0]) || !(b.max[1] > b.min[1]))
    t.fail("max", "expected max > min in both x and y, got min " + vec_text(b.min) + " and max " +
                      vec_text(b.max));
  const std::string extent = box_text(b.min[0], b.min[1], b.max[0], b.max[1]);
  if (!inside_domain(scene, b.min[0], b.min[1], b.min[0], b.min[1]))
    t.fail("min",
           "block '" + b.name + "' " + extent + " lies outside the domain " + domain_text(scene));
  if (!inside_domain(scene, b.max[0], b.max[1], b.max[0], b.max[1]))
    t.fail("max",
           "block '" + b.name + "' " + extent + " lies outside the domain " + domain_text(scene));
}

void read_disc(const Table& t, const Scene& scene, Block& b) {
  b.center = t.vec2("center", "m");
  b.radius = t.real("radius", Range::positive(), "m");
  const Real r = b.radius;
  if (!inside_domain(scene, b.center[0] - r, b.center[1] - r, b.center[0] + r, b.center[1] + r))
    t.fail("center", "disc '" + b.name + "' of radius " + format_real(r) + " m centred at " +
                         vec_text(b.center) + " reaches outside the domain " + domain_text(scene));
}

void read_polygon(const Table& t, const Scene& scene, Block& b) {
  const std::string expected = "an array of at least 3 vertices [x, y] (m)";
  const toml::value& v = array_of(t, "vertices", expected);
  const auto& elements = v.as_array();
  // The checks and the fill cost (vertices)^2 and (sites x vertices).
  constexpr std::size_t most = 10000;
  if (elements.size() > most)
    t.fail("vertices", "expected at most " + std::to_string(most) + " vertices, got " +
                           std::to_string(elements.size()));
  std::vector<Vec2> vertices;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const auto xy = numbers_of(t, "vertices", elements[i], i, 2, "a vertex [x, y] (m)");
    const Vec2 p{xy[0], xy[1]};
    if (!inside_domain(scene, p[0], p[1], p[0], p[1]))
      fail(t.context(), &elements[i], t.key_path("vertices"),
           "vertex " + std::to_string(i) + " " + vec_text(p) + " lies outside the domain " +
               domain_text(scene));
    if (!vertices.empty() && p == vertices.back())
      fail(t.context(), &elements[i], t.key_path("vertices"),
           "vertex " + std::to_string(i) + " repeats vertex " + std::to_string(i - 1) +
               " (an edge of length 0)");
    vertices.push_back(p);
  }
  // The polygon closes by itself; a last vertex equal to the first is the same polygon.
  if (vertices.size() > 1 && vertices.back() == vertices.front()) vertices.pop_back();
  if (vertices.size() < 3)
    t.fail("vertices", "expected " + expected + ", got " + std::to_string(vertices.size()) +
                           " distinct vertices");
  const auto [i, j] = first_crossing(vertices);
  if (i >= 0)
    t.fail("vertices", "edges " + std::to_string(i) + " (from vertex " + std::to_string(i) +
                           ") and " + std::to_string(j) + " (from vertex " + std::to_string(j) +
                           ") cross or touch: the polygon must be simple (list its vertices "
                           "in order around it)");
  const Real area = signed_area(vertices);
  if (!(std::fabs(area) > 0)) t.fail("vertices", "the polygon has no area (collinear vertices)");
  if (area < 0) std::reverse(vertices.begin(), vertices.end());  // stored counter-clockwise
  b.vertices = vertices;
}

void check_circle_in_domain(const Table& t, const Scene& scene, const CircleShape& c,
                            const std::string& prefix, const toml::value* at) {
  const Real r = c.radius;
  if (inside_domain(scene, c.center[0] - r, c.center[1] - r, c.center[0] + r, c.center[1] + r))
    return;
  fail(t.context(), at ? at : t.find("file"), t.key_path(at ? "circles" : "file"),
       prefix + "the circle at " + vec_text(c.center) + " of radius " + format_real(r) +
           " m reaches outside the domain " + domain_text(scene));
}

void read_circles(const Table& t, const Scene& scene, Block& b) {
  if (t.has("circles") && t.has("file"))
    t.fail("file", "give either circles = [[x, y, r], ...] or file = \"FILE.csv\", not both");
  if (t.has("file")) {
    b.circles_file = t.string("file");
    std::filesystem::path path = b.circles_file;
    if (path.is_relative()) path = std::filesystem::path(scene.file).parent_path() / path;
    const std::string shown = path.lexically_normal().string();
    try {
      b.circles = read_circle_file(path.string(), shown);
    } catch (const CircleFileError& e) {
      t.fail("file", e.what());
    }
    for (const CircleShape& c : b.circles)
      check_circle_in_domain(t, scene, c, shown + ":" + std::to_string(c.line) + ": ", nullptr);
    return;
  }
  const std::string expected =
      "circles = [[x, y, r], ...] (m) or file = \"FILE.csv\" (lines \"x, y, r\")";
  const toml::value& v = array_of(t, "circles", expected);
  const auto& elements = v.as_array();
  if (elements.empty()) t.fail("circles", "expected at least one circle [x, y, r] (m)");
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const auto xyr = numbers_of(t, "circles", elements[i], i, 3, "a circle [x, y, r] (m)");
    if (!(xyr[2] > 0))
      fail(t.context(), &elements[i], t.key_path("circles"),
           "element " + std::to_string(i) + ": expected a positive radius (m), got " +
               format_real(xyr[2]));
    const CircleShape c{{xyr[0], xyr[1]}, xyr[2], 0};
    check_circle_in_domain(t, scene, c, "element " + std::to_string(i) + ": ", &elements[i]);
    b.circles.push_back(c);
  }
}

void read_fill(const Table& t, Block& b) {
  const bool solid = b.kind == ParticleKind::solid;
  // Rectangles keep the lattice unless they ask (the same sites when their sides divide by L0,
  // but with depths and normals); other solid shapes conform by default.
  const bool rectangle = b.shape == BlockShape::rectangle;
  const std::string fill =
      t.choice("fill", {"conforming", "lattice"}, solid && !rectangle ? "conforming" : "lattice");
  if (fill == "conforming" && !solid)
    t.fail("fill",
           "a fluid block is laid on the lattice (fill = \"lattice\"); conforming "
           "layers are for solid shapes");
  b.fill = fill == "conforming" ? BlockFill::conforming : BlockFill::lattice;
  b.around_solids = t.boolean("around_solids", false);
  if (b.around_solids && solid)
    t.fail("around_solids",
           "only a fluid block is laid around the solids (it leaves out its "
           "sites within one spacing of a solid particle)");
  if (t.has("layers")) {
    if (b.fill != BlockFill::conforming)
      t.fail("layers",
             "layers (a hollow solid of the outer layers only) needs fill = "
             "\"conforming\"");
    b.layers = static_cast<int>(t.integer("layers", 1, 1000, "an integer in [1, 1000]"));
  }
}

}  // namespace

const std::vector<std::string>& block_shape_keys() {
  static const std::vector<std::string> keys = {"min",      "max",          "center", "radius",
                                                "vertices", "circles",      "file",   "fill",
                                                "layers",   "around_solids"};
  return keys;
}

void read_block_shape(const Table& t, const Scene& scene, Block& b) {
  const std::string shape =
      t.choice("shape", {"rectangle", "disc", "polygon", "circles"}, "rectangle");
  refuse_other_shapes(t, shape);
  if (shape == "rectangle") {
    b.shape = BlockShape::rectangle;
    read_rectangle(t, scene, b);
  } else if (shape == "disc") {
    b.shape = BlockShape::disc;
    read_disc(t, scene, b);
  } else if (shape == "polygon") {
    b.shape = BlockShape::polygon;
    read_polygon(t, scene, b);
  } else {
    b.shape = BlockShape::circles;
    read_circles(t, scene, b);
  }
  read_fill(t, b);
}

std::string vec_text(const Vec2& v) {
  return "[" + format_real(v[0]) + ", " + format_real(v[1]) + "]";
}

std::string box_text(Real x0, Real y0, Real x1, Real y1) {
  return "[" + format_short(x0) + ", " + format_short(x1) + "] x [" + format_short(y0) + ", " +
         format_short(y1) + "]";
}

std::string domain_text(const Scene& s) {
  return box_text(s.domain.xmin, s.domain.ymin, s.domain.xmax, s.domain.ymax);
}

bool inside_domain(const Scene& s, Real x0, Real y0, Real x1, Real y1) {
  const Real tol = 1e-6 * s.spacing;
  const Box& d = s.domain;
  return x0 >= d.xmin - tol && y0 >= d.ymin - tol && x1 <= d.xmax + tol && y1 <= d.ymax + tol;
}

Real shape_area(const Block& b) {
  switch (b.shape) {
    case BlockShape::rectangle:
      return (b.max[0] - b.min[0]) * (b.max[1] - b.min[1]);
    case BlockShape::disc:
      return pi * b.radius * b.radius;
    case BlockShape::polygon:
      return std::fabs(signed_area(b.vertices));
    case BlockShape::circles: {
      Real area = 0;
      for (const CircleShape& c : b.circles) area += pi * c.radius * c.radius;
      return area;
    }
  }
  return 0;
}

}  // namespace capsph::detail
