#pragma once
// The square droplet's run and bounds, shared by the pair-force test (test_square_droplet.cpp)
// and the CSF one (test_square_droplet_csf.cpp): a 1 mm square of liquid in vacuum relaxes to a
// circle of radius L/sqrt(pi) = 0.5642 mm (docs/method.md section 6).
#include "analysis/drop_analysis.hpp"
#include "scene/particle_builder.hpp"
#include "solver/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace capsph::testing {

struct SquareDropletRelaxation {
  DropMeasurement start;  // the square
  DropMeasurement mean;   // the relaxed drop: the mean of the samples
  double farthest = 0;    // the largest R(theta) maximum among the samples (m)
  long steps = 0;
};

// Capillary time sqrt(rho R^3/sigma) = 1.6 ms, viscous time mu R/sigma = 0.8 ms: 3 ms of
// relaxation, then the mean of 0.5 ms of samples every 20 steps (the shape still rings by
// ~0.5 %).
template <class ExecSpace>
SquareDropletRelaxation relax_square_droplet(const Scene& scene, const DropOptions& options = {}) {
  Simulation<ExecSpace> sim(scene, build_particles(scene));
  SquareDropletRelaxation r;
  r.start = measure_drop(sim.host_state(), scene, options);
  std::vector<DropMeasurement> samples;
  while (sim.time() < 3.5e-3) {
    sim.step();
    if (sim.time() > 3e-3 && sim.steps() % 20 == 0) {
      samples.push_back(measure_drop(sim.host_state(), scene, options));
      r.farthest = std::fmax(r.farthest, samples.back().radius_max);
    }
  }
  EXPECT_FALSE(samples.empty());
  if (!samples.empty()) r.mean = average(samples);
  r.steps = sim.steps();
  return r;
}

// The radius of the circle the square of side 1 mm relaxes to.
inline double square_droplet_radius() { return 1e-3 / std::sqrt(3.14159265358979323846); }

// The outermost particle centres of a bin sit ~L0/2 inside the drop's edge.
inline double outline_radius(const DropMeasurement& m, double spacing) {
  return 0.5 * (m.radius_min + m.radius_max) + 0.5 * spacing;
}

// The bounds both surface tensions are held to, at L0 = 50 um (R = 11 L0):
// - the start is the square: R(theta) from L/2 to L/sqrt(2), 0.72 with 36 bins;
// - the radius from the area (mass over core density) within 2 % of L/sqrt(pi);
// - the outline, which the particles quantise, within half a spacing (4.4 % of R);
// - circular: min/max of R(theta) above 0.95 (a lattice disc of 11 L0 scores 0.92-0.95), and
//   the square's corner mode (0.075-0.08 at the start) below 0.01, a quarter of a spacing of
//   corner left.
inline void expect_relaxed_to_circle(const SquareDropletRelaxation& r, double spacing) {
  const double R = square_droplet_radius();
  EXPECT_LT(r.start.circularity, 0.75);
  EXPECT_NEAR(r.mean.radius_area, R, 0.02 * R);
  EXPECT_NEAR(outline_radius(r.mean, spacing), R, 0.5 * spacing);
  EXPECT_GT(r.mean.circularity, 0.95);
  EXPECT_LT(r.mean.modes[4], 0.01);
}

}  // namespace capsph::testing
