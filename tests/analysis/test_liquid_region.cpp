// [[liquid_region]] measurements (analysis/liquid_region.hpp) on states whose answer is known:
// a lattice block's area in boxes that cut its rows anywhere (the particles' squares tile the
// block, so the count is exact), the front of a column, a compressed column (the rest area is
// the mass's, not the volume's), and the saturation of a box with solid particles in it.
// Host only: plain TEST()s.
#include "analysis/liquid_region.hpp"
#include "scene/particle_builder.hpp"
#include "scene/scene_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using namespace capsph;
constexpr double L0 = 0.01;

// A 0.3 x 0.5 m column of liquid on the lattice at [0.1, 0.4] x [0, 0.5] and a 0.1 x 0.1 solid
// block at [0.5, 0.6] x [0, 0.1].
ParticleState<Kokkos::HostSpace> column(Scene& scene) {
  scene = parse_scene(
      "[domain]\nmin = [-1, -1]\nmax = [2, 2]\n[discretisation]\nspacing = 0.01\n[time]\nend = 1\n"
      "[[material]]\nname = \"water\"\ndensity = 1000\nsound_speed = 10\n"
      "[[material]]\nname = \"rock\"\ndensity = 2500\nsound_speed = 10\n"
      "[[block]]\nname = \"column\"\nmaterial = \"water\"\nmin = [0.1, 0.0]\nmax = [0.4, 0.5]\n"
      "[[block]]\nname = \"rock\"\nkind = \"solid\"\nmaterial = \"rock\"\nmin = [0.5, 0.0]\n"
      "max = [0.6, 0.1]\n",
      "r.toml");
  return build_particles(scene);
}

LiquidRegionProbe box(double x0, double y0, double x1, double y1, int axis = -1, int sign = 1) {
  LiquidRegionProbe p;
  p.min = {x0, y0};
  p.max = {x1, y1};
  p.front_axis = axis;
  p.front_sign = sign;
  return p;
}

TEST(LiquidRegion, BoxesCutThroughRowsAtAnyHeight) {
  Scene scene;
  const auto s = column(scene);
  for (const double y0 : {-0.05, 0.0, 0.0137, 0.25, 0.4991}) {
    SCOPED_TRACE(y0);
    // The box holds the column from y0 up; its area is the part of [0, 0.5] above y0.
    const auto m = measure_liquid_region(s, scene.materials, box(0.1, y0, 0.4, 0.9, 1, 1));
    const double expected = 0.3 * (0.5 - std::fmax(0.0, y0));
    EXPECT_NEAR(m.liquid_area, expected, 1e-12);
    EXPECT_EQ(m.solid_area, 0);
    EXPECT_NEAR(m.pore_area, 0.3 * (0.9 - y0), 1e-12);
    // The front is where a flat column of the same area ends: the block's top, 0.5.
    EXPECT_NEAR(m.front, y0 + expected / 0.3, 1e-12);
  }
  // A box wider than the column: the front divides by the box's width (no solid in it).
  const auto wide = measure_liquid_region(s, scene.materials, box(0.0, 0.0, 0.45, 0.6, 1, 1));
  EXPECT_NEAR(wide.front, 0.3 * 0.5 / 0.45, 1e-12);
  // Towards -x from the box's right edge, and a front that runs along x.
  const auto left = measure_liquid_region(s, scene.materials, box(0.2, 0.0, 0.45, 0.5, 0, -1));
  EXPECT_NEAR(left.front, 0.45 - 0.2 * 0.5 / 0.5, 1e-12);
}

TEST(LiquidRegion, SaturationOfThePoreSpace) {
  Scene scene;
  const auto s = column(scene);
  // A box over the column's right part and half of the solid block.
  const auto m = measure_liquid_region(s, scene.materials, box(0.3, 0.0, 0.55, 0.2));
  EXPECT_NEAR(m.liquid_area, 0.1 * 0.2, 1e-12);
  EXPECT_NEAR(m.solid_area, 0.05 * 0.1, 1e-12);
  EXPECT_NEAR(m.pore_area, 0.25 * 0.2 - 0.05 * 0.1, 1e-12);
  EXPECT_NEAR(m.saturation, 0.02 / 0.045, 1e-12);
  EXPECT_EQ(m.front, 0);  // no front direction asked
}

TEST(LiquidRegion, CompressionKeepsTheRestArea) {
  Scene scene;
  auto s = column(scene);
  // Squeeze the column by 3 % towards its bottom: the same mass, so the same rest area, and a
  // box over all of it still counts every particle whole.
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.kind(i) == static_cast<int>(ParticleKind::fluid)) {
      s.y(i) *= 0.97;
      s.rho(i) = 1000 / 0.97;
    }
  const auto m = measure_liquid_region(s, scene.materials, box(0.0, -0.1, 0.45, 0.9, 1, 1));
  EXPECT_NEAR(m.liquid_area, 0.3 * 0.5, 1e-12);
  EXPECT_NEAR(m.front, -0.1 + 0.3 * 0.5 / 0.45, 1e-12);
}

}  // namespace
