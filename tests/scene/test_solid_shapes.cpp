// Solid shapes (scene/shape_layout.hpp, docs/scene_reference.md "Particle layout"): discs,
// polygons and circle lists on conforming layers and on the lattice. Counts against the rule
// each fill states, depths and normals against the geometry (the distance of every site to the
// exact surface), rest areas against the shapes' areas, the minimum spacing, and the circle
// file's reader with its messages. Host-only: plain TEST()s.
// Over 400 lines: one test per fill rule and shape, sharing the geometry helpers at the top.
#include "scene/circle_file.hpp"
#include "scene/particle_builder.hpp"
#include "scene/scene_description.hpp"
#include "scene/scene_reader.hpp"
#include "scene/shape_geometry.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace capsph;
constexpr double pi = 3.14159265358979323846;
constexpr double L0 = 0.01;

// A scene of one fluid block far from the origin and the given solid blocks, domain [-1, 2]^2.
std::string scene_text(const std::string& blocks) {
  return "[domain]\nmin = [-1, -1]\nmax = [2, 2]\n[discretisation]\nspacing = 0.01\n"
         "[time]\nend = 1\n"
         "[[material]]\nname = \"water\"\ndensity = 1000\nsound_speed = 10\n"
         "[[material]]\nname = \"rock\"\ndensity = 2500\nsound_speed = 10\n"
         "[[block]]\nname = \"far\"\nmaterial = \"water\"\nmin = [1.5, 1.5]\nmax = [1.6, 1.6]\n" +
         blocks;
}

std::string solid(const std::string& name, const std::string& keys) {
  return "[[block]]\nname = \"" + name + "\"\nkind = \"solid\"\nmaterial = \"rock\"\n" + keys;
}

// The particles of every block after the far fluid block (100 particles).
struct Sites {
  std::vector<double> x, y, mass, nx, ny, depth;
  std::size_t size() const { return x.size(); }
};
Sites solids_of(const std::string& blocks, const std::string& file = "s.toml") {
  const auto p = build_particles(parse_scene(scene_text(blocks), file));
  Sites s;
  for (std::size_t i = 100; i < p.size(); ++i) {
    s.x.push_back(p.x(i));
    s.y.push_back(p.y(i));
    s.mass.push_back(p.mass(i));
    s.nx.push_back(p.surface_nx(i));
    s.ny.push_back(p.surface_ny(i));
    s.depth.push_back(p.surface_depth(i));
  }
  return s;
}

// Brute force: the smallest distance between two sites.
double min_spacing(const Sites& s) {
  double best = 1e300;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j)
      best = std::min(best, std::hypot(s.x[i] - s.x[j], s.y[i] - s.y[j]));
  return best;
}

double total_area(const Sites& s) {
  double a = 0;
  for (const double m : s.mass) a += m / 2500;
  return a;
}

// Distance from (x, y) to the boundary of a polygon, by brute force over its edges.
double polygon_distance(const std::vector<Vec2>& v, double x, double y) {
  double best = 1e300;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 &a = v[i], &b = v[(i + 1) % v.size()];
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    const double t =
        std::clamp(((x - a[0]) * ex + (y - a[1]) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    best = std::min(best, std::hypot(a[0] + t * ex - x, a[1] + t * ey - y));
  }
  return best;
}

std::string vertices_text(const std::vector<Vec2>& v) {
  std::string s = "vertices = [";
  char buffer[64];
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "%s[%.17g, %.17g]", i ? ", " : "", v[i][0], v[i][1]);
    s += buffer;
  }
  return s + "]\n";
}

TEST(SolidShapes, ConformingDiscIsRingsUnderItsSurface) {
  for (const double radius : {0.054, 0.0627, 0.1, 0.004}) {
    SCOPED_TRACE(radius);
    const double cx = 0.31, cy = 0.42;
    char keys[160];
    std::snprintf(keys, sizeof keys, "shape = \"disc\"\ncenter = [%.17g, %.17g]\nradius = %.17g\n",
                  cx, cy, radius);
    const Sites s = solids_of(solid("grain", keys));
    // The rule: ring k at r_k = R - (k + 1/2) L0 for k < floor(R/L0), round(2 pi r_k / L0)
    // sites on it, and a centre site when the core left inside the last ring is >= 0.3 L0.
    const int rings = static_cast<int>(std::floor(radius / L0 + 1e-6));
    std::size_t expected = 0;
    for (int k = 0; k < rings; ++k)
      expected += std::max(1L, std::lround(2 * pi * (radius - (k + 0.5) * L0) / L0));
    const double core = radius - rings * L0;
    if (rings == 0 || core >= 0.3 * L0) ++expected;
    EXPECT_EQ(s.size(), expected);
    if (radius == 0.054) {
      EXPECT_EQ(s.size(), 93u);  // the worked example of the scene reference
    }
    // The rest areas add up to the disc (the core's area goes to the centre or the last ring).
    EXPECT_NEAR(total_area(s), pi * radius * radius, 1e-12 * radius * radius);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double r = std::hypot(s.x[i] - cx, s.y[i] - cy);
      if (r < 1e-12) {
        EXPECT_EQ(s.depth[i], 0);  // the centre: no direction
        continue;
      }
      // Depth against the exact circle; the layer depths are (k + 1/2) L0.
      EXPECT_NEAR(s.depth[i], radius - r, 1e-12);
      const double layer = s.depth[i] / L0 - 0.5;
      EXPECT_NEAR(layer, std::round(layer), 1e-9);
      // The normal is radial, out of the grain.
      EXPECT_NEAR(s.nx[i], (s.x[i] - cx) / r, 1e-12);
      EXPECT_NEAR(s.ny[i], (s.y[i] - cy) / r, 1e-12);
    }
    // Neighbours about L0 apart: along a ring 2 pi r_k / n_k is within 1/(2 n_k) of L0 and
    // across rings L0; the innermost rings of few sites are the closest (r = 0.9 L0 holds 6).
    if (s.size() > 1) {
      EXPECT_GT(min_spacing(s), 0.85 * L0);
    }
  }
}

TEST(SolidShapes, AlignedRectangleConformsToTheLattice) {
  // A rectangle whose sides divide by L0: its conforming layers are the lattice rows and
  // columns, site for site, and its depths are the distances to the rectangle's sides.
  const std::vector<Vec2> v = {{0.1, 0.2}, {0.5, 0.2}, {0.5, 0.5}, {0.1, 0.5}};
  const Sites polygon = solids_of(solid("p", "shape = \"polygon\"\n" + vertices_text(v)));
  const Sites lattice = solids_of(solid("r", "min = [0.1, 0.2]\nmax = [0.5, 0.5]\n"));
  ASSERT_EQ(polygon.size(), 40u * 30u);
  ASSERT_EQ(lattice.size(), polygon.size());
  std::vector<std::pair<long, long>> a, b;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    a.emplace_back(std::lround(polygon.x[i] / (L0 / 2)), std::lround(polygon.y[i] / (L0 / 2)));
    b.emplace_back(std::lround(lattice.x[i] / (L0 / 2)), std::lround(lattice.y[i] / (L0 / 2)));
    // On the lattice to round-off (lattice sites sit at half-integer multiples of L0 here).
    EXPECT_NEAR(polygon.x[i] / (L0 / 2), std::round(polygon.x[i] / (L0 / 2)), 1e-9);
    EXPECT_NEAR(polygon.y[i] / (L0 / 2), std::round(polygon.y[i] / (L0 / 2)), 1e-9);
    EXPECT_NEAR(polygon.depth[i], polygon_distance(v, polygon.x[i], polygon.y[i]), 1e-12);
    EXPECT_NEAR(polygon.mass[i], 2500 * L0 * L0, 1e-9 * 2500 * L0 * L0);
  }
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b);
  // A lattice rectangle carries no surface data (it keeps today's physics).
  for (const double d : lattice.depth) EXPECT_EQ(d, 0);
}

// Checks every site of a conforming polygon against the geometry; returns the sites.
Sites check_conforming_polygon(const std::vector<Vec2>& v) {
  const Sites s = solids_of(solid("p", "shape = \"polygon\"\n" + vertices_text(v)));
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_TRUE(inside_polygon(v, s.x[i], s.y[i], 0)) << s.x[i] << " " << s.y[i];
    // Each site lies on its layer: exactly (k + 1/2) L0 from the nearest point of the surface.
    const double d = polygon_distance(v, s.x[i], s.y[i]);
    EXPECT_NEAR(s.depth[i], d, 1e-9 * L0);
    const double layer = d / L0 - 0.5;
    EXPECT_NEAR(layer, std::round(layer), 1e-9);
    // The normal is a unit vector that leads from the site to the surface: the site moved by
    // depth along it lands on the boundary.
    EXPECT_NEAR(std::hypot(s.nx[i], s.ny[i]), 1, 1e-12);
    EXPECT_LT(polygon_distance(v, s.x[i] + s.depth[i] * s.nx[i], s.y[i] + s.depth[i] * s.ny[i]),
              1e-9 * L0);
  }
  return s;
}

TEST(SolidShapes, RotatedSquareHasLayersAlongItsSides) {
  // A square of side 20 L0 rotated by 30 degrees: 10 layers, 4 (20 - 2k - 1) sites each.
  const double c = std::cos(pi / 6), sn = std::sin(pi / 6), half = 0.1;
  std::vector<Vec2> v;
  for (const auto& corner :
       {Vec2{-half, -half}, Vec2{half, -half}, Vec2{half, half}, Vec2{-half, half}})
    v.push_back({0.4 + c * corner[0] - sn * corner[1], 0.4 + sn * corner[0] + c * corner[1]});
  const Sites s = check_conforming_polygon(v);
  std::size_t expected = 0;
  for (int k = 0; k < 10; ++k) expected += 4 * (20 - 2 * k - 1);
  EXPECT_EQ(s.size(), expected);  // = 20^2, as on the lattice of the unrotated square
  EXPECT_NEAR(total_area(s), 0.2 * 0.2, 1e-9);
  EXPECT_GT(min_spacing(s), 0.99 * L0);
}

TEST(SolidShapes, ConcavePolygonRoundsItsReflexCorner) {
  // An L of arms 30 L0 long and 12 L0 wide, with its vertices given clockwise (the reader
  // reorders them) and corners off the lattice.
  const std::vector<Vec2> v = {{0.0013, 0.0021}, {0.0013, 0.3021}, {0.1213, 0.3021},
                               {0.1213, 0.1221}, {0.3013, 0.1221}, {0.3013, 0.0021}};
  const Sites s = check_conforming_polygon(v);
  EXPECT_NEAR(std::fabs(signed_area(v)), 0.3 * 0.3 - 0.18 * 0.18, 1e-12);
  // Area: within the corners' and the collapsed core's share of a layer.
  EXPECT_NEAR(total_area(s), std::fabs(signed_area(v)), 0.02 * std::fabs(signed_area(v)));
  // Pieces meet at mitres and arcs; no two sites closer than L0/2.
  EXPECT_GE(min_spacing(s), 0.5 * L0 * (1 - 1e-9));
  // Sites round the reflex vertex (0.1213, 0.1221) on arcs (in the quadrant below and left of
  // it, off both edges' offsets), on every layer from the second on (the first layer's arc,
  // 0.79 L0 long, holds only its end points).
  int on_arcs = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double r = std::hypot(s.x[i] - 0.1213, s.y[i] - 0.1221);
    const double layer = r / L0 - 0.5;
    if (std::fabs(layer - std::round(layer)) < 1e-9 && s.x[i] < 0.1213 - 1e-6 &&
        s.y[i] < 0.1221 - 1e-6)
      ++on_arcs;
  }
  EXPECT_GE(on_arcs, 5);
}

TEST(SolidShapes, LatticePolygonTakesTheSitesInside) {
  const std::vector<Vec2> v = {{0.0, 0.0}, {0.3, 0.05}, {0.12, 0.27}};
  const Sites s =
      solids_of(solid("p", "shape = \"polygon\"\nfill = \"lattice\"\n" + vertices_text(v)));
  // Brute force over the bounding box's lattice.
  std::size_t expected = 0;
  const auto xs = lattice_positions(0.0, 0.3, L0), ys = lattice_positions(0.0, 0.27, L0);
  for (const double y : ys)
    for (const double x : xs) expected += inside_polygon(v, x, y, 1e-6 * L0);
  EXPECT_EQ(s.size(), expected);
  EXPECT_NEAR(static_cast<double>(s.size()) * L0 * L0, std::fabs(signed_area(v)),
              0.1 * std::fabs(signed_area(v)));
  for (std::size_t i = 0; i < s.size(); ++i)
    EXPECT_NEAR(s.depth[i], polygon_distance(v, s.x[i], s.y[i]), 1e-12);
}

TEST(SolidShapes, CirclesFormTheirUnion) {
  // Two overlapping grains, one grain inside the first and a copy of the second: the union of
  // the first two. No two sites closer than L0/2, every site inside the union, and the lens
  // where they overlap filled.
  const std::string two = "[0.2, 0.2, 0.06], [0.28, 0.21, 0.05]";
  const Sites both = solids_of(solid("pack", "shape = \"circles\"\ncircles = [" + two + "]\n"));
  const Sites extra = solids_of(solid("pack", "shape = \"circles\"\ncircles = [" + two +
                                                  ", [0.19, 0.2, 0.03], [0.28, 0.21, 0.05]]\n"));
  ASSERT_EQ(both.size(), extra.size());
  EXPECT_GE(min_spacing(both), 0.5 * L0 * (1 - 1e-9));
  bool lens = false;
  for (std::size_t i = 0; i < both.size(); ++i) {
    const double r1 = std::hypot(both.x[i] - 0.2, both.y[i] - 0.2);
    const double r2 = std::hypot(both.x[i] - 0.28, both.y[i] - 0.21);
    EXPECT_TRUE(r1 <= 0.06 || r2 <= 0.05);
    lens = lens || (r1 < 0.06 - L0 && r2 < 0.05 - L0);
    // The depth is that of the deepest circle holding the site.
    EXPECT_NEAR(both.depth[i], std::max(0.06 - r1, 0.05 - r2), 1e-12);
  }
  EXPECT_TRUE(lens);
  // Apart, the circles are each their own disc: counts add up.
  const Sites apart = solids_of(
      solid("pack", "shape = \"circles\"\ncircles = [[0.2, 0.2, 0.06], [0.5, 0.5, 0.05]]\n"));
  const Sites a = solids_of(solid("g", "shape = \"disc\"\ncenter = [0.2, 0.2]\nradius = 0.06\n"));
  const Sites b = solids_of(solid("g", "shape = \"disc\"\ncenter = [0.5, 0.5]\nradius = 0.05\n"));
  EXPECT_EQ(apart.size(), a.size() + b.size());
}

TEST(SolidShapes, HollowLayersAndLatticeDiscs) {
  // layers = 3: only the outer three rings.
  const Sites hollow =
      solids_of(solid("g", "shape = \"disc\"\ncenter = [0.2, 0.2]\nradius = 0.1\nlayers = 3\n"));
  std::size_t expected = 0;
  for (int k = 0; k < 3; ++k) expected += std::lround(2 * pi * (0.1 - (k + 0.5) * L0) / L0);
  EXPECT_EQ(hollow.size(), expected);
  for (const double d : hollow.depth) EXPECT_LT(d, 3 * L0);
  // A solid disc on the lattice: the fluid rule's sites (316 for R = 10 L0), with depths to the
  // circle.
  const Sites lattice = solids_of(
      solid("g", "shape = \"disc\"\ncenter = [0, 0]\nradius = 0.1\nfill = \"lattice\"\n"));
  EXPECT_EQ(lattice.size(), 316u);
  for (std::size_t i = 0; i < lattice.size(); ++i)
    EXPECT_NEAR(lattice.depth[i], 0.1 - std::hypot(lattice.x[i], lattice.y[i]), 1e-12);
}

TEST(SolidShapes, FluidLaidAroundSolids) {
  // A liquid block over a grain and a plate at a periodic seam: the sites within L0 of a solid
  // are left out (brute force over the block's lattice, minimum image), the rest kept. The
  // lattice plate's neighbours are exactly L0 away, so they stay.
  const std::string text =
      "[domain]\nmin = [0, -0.1]\nmax = [0.5, 0.4]\nperiodic_x = true\n[discretisation]\n"
      "spacing = 0.01\n[time]\nend = 1\n"
      "[[material]]\nname = \"water\"\ndensity = 1000\nsound_speed = 10\n"
      "[[block]]\nname = \"liquid\"\nmaterial = \"water\"\nmin = [0, 0]\nmax = [0.5, 0.3]\n"
      "around_solids = true\n"
      "[[block]]\nname = \"grain\"\nkind = \"solid\"\nmaterial = \"water\"\nshape = \"disc\"\n"
      "center = [0.2, 0.15]\nradius = 0.0634\n"
      "[[block]]\nname = \"plate\"\nkind = \"solid\"\nmaterial = \"water\"\n"
      "min = [0.47, 0.1]\nmax = [0.5, 0.2]\n";
  const Scene scene = parse_scene(text, "a.toml");
  const auto p = build_particles(scene);
  std::vector<std::size_t> solids;
  std::size_t fluid = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind(i) == static_cast<int>(ParticleKind::fluid)) {
      ++fluid;
    } else {
      solids.push_back(i);
    }
  }
  auto near_solid = [&](double x, double y) {
    for (const std::size_t j : solids) {
      double dx = x - p.x(j);
      dx -= 0.5 * std::round(dx / 0.5);  // the period
      if (std::hypot(dx, y - p.y(j)) < L0 * (1 - 1e-6)) return true;
    }
    return false;
  };
  std::size_t expected = 0;
  for (const double y : lattice_positions(0, 0.3, L0))
    for (const double x : lattice_positions(0, 0.5, L0)) expected += !near_solid(x, y);
  EXPECT_EQ(fluid, expected);
  // The lattice block minus the plate's 30 sites and the disc with its one-spacing fringe.
  EXPECT_LT(fluid, 50u * 30u - 30u - 120u);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind(i) == static_cast<int>(ParticleKind::fluid)) {
      EXPECT_FALSE(near_solid(p.x(i), p.y(i)));
    }
}

TEST(SolidShapes, CircleFileIsReadAndDescribedInline) {
  capsph::testing::TempDir dir("shapes");
  {
    std::ofstream csv(dir.path() / "pack.csv", std::ios::binary);
    csv << "\xEF\xBB\xBFx, y, r\r\n# two grains\r\n\r\n0.2, 0.2, 0.06\r\n 0.5 ,0.5,5e-2\r\n";
  }
  const std::string text = scene_text(solid("pack", "shape = \"circles\"\nfile = \"pack.csv\"\n"));
  {
    std::ofstream toml(dir.path() / "s.toml");
    toml << text;
  }
  const Scene s = read_scene((dir.path() / "s.toml").string());
  ASSERT_EQ(s.blocks.size(), 2u);
  const Block& b = s.blocks[1];
  ASSERT_EQ(b.circles.size(), 2u);
  EXPECT_EQ(b.circles[0].line, 4);
  EXPECT_EQ(b.circles[1].line, 5);
  EXPECT_EQ(b.circles[1].radius, 0.05);
  EXPECT_EQ(b.fill, BlockFill::conforming);
  // The description writes the circles out: it reads back without the file, to the same
  // parameters (comments aside: the file's name) and the same sites.
  const Scene again = parse_scene(describe_scene(s), "elsewhere/run.toml");
  auto without_comments = [](const std::string& description) {
    std::string out, line;
    std::istringstream in(description);
    while (std::getline(in, line))
      if (line.rfind("#", 0) != 0) out += line + "\n";
    return out;
  };
  EXPECT_EQ(without_comments(describe_scene(again)), without_comments(describe_scene(s)));
  const auto p = build_particles(s), q = build_particles(again);
  ASSERT_EQ(p.size(), q.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.x(i), q.x(i));
    EXPECT_EQ(p.surface_depth(i), q.surface_depth(i));
  }
}

TEST(SolidShapes, ShapeAndProbeKeysReadBackFromTheDescription) {
  const std::string text = scene_text(
      solid("wedge",
            "shape = \"polygon\"\nfill = \"lattice\"\n"
            "vertices = [[0.0, 0.0], [0.1, 0.3], [0.3, 0.0], [0.0, 0.0]]\n") +
      solid("shell", "shape = \"circles\"\ncircles = [[0.6, 0.6, 0.1]]\nlayers = 2\n") +
      "[[block]]\nname = \"pool\"\nmaterial = \"water\"\nmin = [-0.5, -0.5]\n"
      "max = [-0.1, -0.1]\naround_solids = true\n"
      "[[liquid_region]]\nname = \"slot\"\nmin = [0.0, 0.1]\nmax = [0.2, 0.9]\nfront = \"-x\"\n"
      "[[liquid_region]]\nname = \"all\"\nmin = [-1, -1]\nmax = [2, 2]\n");
  const Scene s = parse_scene(text, "k.toml");
  const Block& wedge = s.blocks[1];
  EXPECT_EQ(wedge.shape, BlockShape::polygon);
  EXPECT_EQ(wedge.fill, BlockFill::lattice);
  // The closing vertex is dropped and the clockwise list stored counter-clockwise.
  ASSERT_EQ(wedge.vertices.size(), 3u);
  EXPECT_GT(signed_area(wedge.vertices), 0);
  EXPECT_NEAR(signed_area(wedge.vertices), 0.3 * 0.3 / 2, 1e-15);
  EXPECT_EQ(s.blocks[2].fill, BlockFill::conforming);
  EXPECT_EQ(s.blocks[2].layers, 2);
  EXPECT_TRUE(s.blocks[3].around_solids);
  ASSERT_EQ(s.liquid_region_probes.size(), 2u);
  EXPECT_EQ(s.liquid_region_probes[0].front_axis, 0);
  EXPECT_EQ(s.liquid_region_probes[0].front_sign, -1);
  EXPECT_EQ(s.liquid_region_probes[1].front_axis, -1);
  const std::string described = describe_scene(s);
  const Scene again = parse_scene(described, "k.toml");
  EXPECT_EQ(describe_scene(again), described);
  EXPECT_EQ(again.blocks[1].vertices, wedge.vertices);
  EXPECT_EQ(build_particles(again).size(), build_particles(s).size());
}

TEST(SolidShapes, CircleFileErrorsNameTheLine) {
  struct Case {
    std::string text, fragment;
    int line;
  };
  const std::vector<Case> cases = {
      {"0.1, 0.1, 0.01\n0.2, 0.2\n", "pack.csv:2: expected three comma-separated numbers", 2},
      {"x,y,r\n0.1, abc, 0.01\n", "pack.csv:2: field y: expected a finite number (m), got 'abc'",
       2},
      {"# c\n0.1, 0.1, -0.01\n", "pack.csv:2: field r: expected a positive radius", 2},
      {"0.1, 0.1, nan\n", "pack.csv:1: field r: expected a finite number", 1},
      {"0.1, 0.1, 0.01, 4\n", "got 4 fields", 1},
      {"0.1, 0.1, 1e999\n", "field r: expected a finite number", 1},
      {"0.1, 0.1, 0.01x\n", "got '0.01x'", 1},
      {"x, y, r\n# nothing\n", "pack.csv: holds no circles", 0},
      {"0.1, 0.1, 0.01\nx, y, r\n", "pack.csv:2: field x", 2},  // a header only first
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    try {
      parse_circle_file(c.text, "pack.csv");
      ADD_FAILURE() << "no error";
    } catch (const CircleFileError& e) {
      EXPECT_NE(std::string(e.what()).find(c.fragment), std::string::npos) << e.what();
      EXPECT_EQ(e.line(), c.line);
    }
  }
  EXPECT_THROW(read_circle_file("/no/such/pack.csv", "pack.csv"), CircleFileError);
}

}  // namespace
