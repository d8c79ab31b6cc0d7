// Contact-angle measurement on synthetic particle sets with known angles (docs/method.md §7):
// liquid filling a slot of half-width a under a circular meniscus that meets both walls at the
// angle theta (cos theta = a / R), and a sessile cap. Particles near the surface lie in layers
// of spacing L0 parallel to it, as a relaxed SPH liquid's do (a square lattice cut by the
// surface would leave a staircase that no real run has); deeper down, a square lattice. The
// measured angle must be within 1 degree (the bound).
#include "analysis/contact_angle.hpp"
#include "support/backends.hpp"

#include <cmath>
#include <cstdio>

namespace {

using namespace capsph;
constexpr double pi = 3.14159265358979323846;

struct Slot {
  ParticleState<Kokkos::HostSpace> state;
  CellGrid grid;
};

// Particles in layers on circles concentric with a circular surface of centre (cx, cy) and
// radius R (liquid outside the circle when `outside`, else inside), `layers` deep, inside
// `keep`; then a square lattice for the rest of `keep` deeper than the layers.
template <class Keep>
ParticleState<Kokkos::HostSpace> layered_liquid(double cx, double cy, double R, bool outside,
                                                double L0, Keep keep, Box box) {
  std::vector<double> xs, ys;
  const int layers = 8;
  for (int k = 0; k < layers; ++k) {
    const double r = outside ? R + (k + 0.5) * L0 : R - (k + 0.5) * L0;
    // Points at arc spacing L0, over the part of the circle within the box's reach.
    const double half = std::fmin(pi, (box.xmax - box.xmin + box.ymax - box.ymin) / r);
    const double centre =
        std::atan2(0.5 * (box.ymin + box.ymax) - cy, 0.5 * (box.xmin + box.xmax) - cx);
    const long n = static_cast<long>(2 * half * r / L0);
    for (long m = 0; m <= n; ++m) {
      const double phi = centre - half + 2 * half * m / std::fmax(1.0, double(n));
      const double x = cx + r * std::cos(phi), y = cy + r * std::sin(phi);
      if (keep(x, y)) {
        xs.push_back(x);
        ys.push_back(y);
      }
    }
  }
  const double depth = layers * L0;
  for (double y = box.ymin + 0.5 * L0; y < box.ymax; y += L0)
    for (double x = box.xmin + 0.5 * L0; x < box.xmax; x += L0) {
      const double r = std::hypot(x - cx, y - cy);
      const bool deep = outside ? r > R + depth : r < R - depth;
      if (deep && keep(x, y)) {
        xs.push_back(x);
        ys.push_back(y);
      }
    }
  ParticleState<Kokkos::HostSpace> state(xs.size());
  for (std::size_t k = 0; k < xs.size(); ++k) {
    state.x(k) = xs[k];
    state.y(k) = ys[k];
    state.kind(k) = static_cast<int>(ParticleKind::fluid);
    state.id(k) = static_cast<int>(k);
  }
  return state;
}

// A slot 0 < x < 2a with liquid below a meniscus through (0, depth0) and (2a, depth0) meeting
// the walls at theta through the liquid.
Slot make_slot(double theta_deg, double a, double L0, double depth0) {
  const double theta = theta_deg * pi / 180, c = std::cos(theta);
  const double R = a / std::fabs(c), yc = depth0 + a * std::tan(theta);
  auto in_slot = [&](double x, double y) { return x > 0 && x < 2 * a && y > 0; };
  Slot slot;
  // theta < 90: the meniscus is the lower arc of a circle above, liquid outside the circle;
  // theta > 90: the upper arc of a circle below, liquid inside it.
  auto keep = [&](double x, double y) {
    const bool below = c > 0 ? y < yc : true;
    return in_slot(x, y) && below && y < depth0 + a + 5 * L0;
  };
  if (std::fabs(c) < 1e-9)  // 90 degrees: a flat surface, a lattice with its top row at depth0
    slot.state =
        layered_liquid(a, -1e6, 1e6 + depth0, false, L0, in_slot, Box{0, 0, 2 * a, depth0});
  else
    slot.state = layered_liquid(a, yc, R, c > 0, L0, keep, Box{0, 0, 2 * a, depth0 + a});
  slot.grid = make_cell_grid(Box{-10 * L0, -10 * L0, 2 * a + 10 * L0, depth0 + 3 * a}, 3.9 * L0,
                             false, false);
  return slot;
}

struct Measured {
  double left, right;
};

Measured measure(const Slot& slot, double L0, ContactLineWindow window) {
  const LiquidField liquid(slot.state, slot.grid, SmoothingKernelKind::gaussian, 1.3 * L0, L0);
  // The walls are the planes x = 0 and x = 2a; liquid lies below the contact lines (-y).
  const double a2 = slot.grid.x0 + slot.grid.length_x - 10 * L0;
  const auto left = measure_contact_angle(liquid, WallLine{0, 0, 1, 0}, {0, -1}, window);
  const auto right = measure_contact_angle(liquid, WallLine{a2, 0, -1, 0}, {0, -1}, window);
  EXPECT_TRUE(left.valid && right.valid);
  return {left.degrees, right.degrees};
}

TEST(ContactAngle, SyntheticMenisciWithinOneDegree) {
  const double L0 = 1.0, a = 27.0, h = 1.3 * L0;  // the tube's half-width in spacings
  for (double theta : {30.0, 45.0, 65.0, 90.0, 110.0, 120.0, 150.0}) {
    const Slot slot = make_slot(theta, a, L0, 40.0);
    const Measured m = measure(slot, L0, {2 * h, 8 * h});
    std::printf("theta %6.1f: left %7.2f right %7.2f\n", theta, m.left, m.right);
    EXPECT_NEAR(m.left, theta, 1.0);
    EXPECT_NEAR(m.right, theta, 1.0);
  }
}

// Sensitivity to the fit window, reported. Windows that start 2h or more from the wall stay within
// 1 degree; closer than that the missing neighbours beyond the wall bend the level set
// (measured: 69.3 and 69.8 degrees for [1h, 6h] at 65), so the default window is [2h, 8h].
TEST(ContactAngle, FitWindowSensitivity) {
  const double L0 = 1.0, a = 27.0, h = 1.3 * L0;
  const Slot slot = make_slot(65.0, a, L0, 40.0);
  for (auto w : {ContactLineWindow{h, 6 * h}, ContactLineWindow{2 * h, 6 * h},
                 ContactLineWindow{2 * h, 8 * h}, ContactLineWindow{2 * h, 10 * h},
                 ContactLineWindow{3 * h, 12 * h}}) {
    const Measured m = measure(slot, L0, w);
    std::printf("window [%.1f h, %.1f h]: left %.2f right %.2f (true 65)\n", w.near / h, w.far / h,
                m.left, m.right);
    if (w.near < 2 * h) continue;
    EXPECT_NEAR(m.left, 65.0, 1.0);
    EXPECT_NEAR(m.right, 65.0, 1.0);
  }
}

// An analytic sessile cap: a 2D circular cap of radius R on a horizontal wall, tan(theta/2) =
// 2H/L (docs/method.md 7). Both contact lines must give theta within 1 degree.
TEST(ContactAngle, SessileCap) {
  const double L0 = 1.0, h = 1.3 * L0;
  for (double theta : {45.0, 65.0, 120.0}) {
    const double t = theta * pi / 180, R = 40.0, yc = -R * std::cos(t);  // wall at y = 0
    Slot s;
    s.state = layered_liquid(
        0, yc, R, false, L0, [](double, double y) { return y > 0; }, Box{-60, 0, 60, 90});
    s.grid = make_cell_grid(Box{-80, -10, 80, 100}, 3.9 * L0, false, false);
    const LiquidField liquid(s.state, s.grid, SmoothingKernelKind::gaussian, h, L0);
    const auto left = measure_contact_angle(liquid, WallLine{0, 0, 0, 1}, {1, 0}, {2 * h, 8 * h});
    const auto right = measure_contact_angle(liquid, WallLine{0, 0, 0, 1}, {-1, 0}, {2 * h, 8 * h});
    std::printf("sessile theta %.0f: left %.2f right %.2f\n", theta, left.degrees, right.degrees);
    EXPECT_NEAR(left.degrees, theta, 1.0);
    EXPECT_NEAR(right.degrees, theta, 1.0);
  }
}

}  // namespace
