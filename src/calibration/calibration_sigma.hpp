#pragma once
// Surface-tension calibration from Laplace drops (docs/method.md sections 3 and 8).
//
// The continuum estimate sigma = -(n^2/3) s int r^3 F(r) dr assumes a uniform liquid with pair
// correlation 1 at the lattice density n = 1/L0^2; the particles do not arrange like that (the
// bulk is compressed by the cohesion, the surface layer is structured), so the surface tension
// a pair-force shape, range, kernel and resolution actually produce differs by a factor of
// order 1. calibrate_surface_tension() measures it: it runs circular drops of several radii,
// fits the interior pressure against 1/R (2D Laplace: P_in = sigma/R, vacuum outside) and
// returns measured / estimated. strength_for_surface_tension() (scene/pair_force_continuum.hpp)
// then turns a physical sigma (N/m) into the strength s that produces it at that shape and
// resolution. docs/capillary.md gives the measured ratios for the cases of this repository.
#include "analysis/drop_analysis.hpp"
#include "scene/pair_force_continuum.hpp"

#include <vector>

namespace capsph {

struct CalibrationSettings {
  // Drop radii (m); empty: 12, 18 and 24 spacings (the smallest keeps its core, R/2, more than
  // a pair-force range of 4 L0 away from the interface).
  std::vector<Real> radii;
  // Time after the scene's relaxation phase before sampling starts (s), and between samples
  // (s; 0: 20 steps). Samples run until the scene's end time.
  Real settle = 0;
  Real sample_interval = 0;
  // Laplace jump: the total mechanical pressure of the core (true, the default) or its EOS
  // pressure alone (false; its slope exceeds sigma because the virial of the pair force grows
  // with the compression it causes, see docs/capillary.md).
  bool use_virial_pressure = true;
  DropOptions drop;
};

struct LaplaceDrop {
  Real radius = 0;           // the disc radius asked for (m)
  DropMeasurement measured;  // time average over the samples
  std::size_t samples = 0;
  long steps = 0;
};

struct SigmaCalibration {
  std::vector<LaplaceDrop> drops;
  LineFit virial_fit;        // core total pressure vs 1/R_area
  LineFit eos_fit;           // core EOS pressure vs 1/R_area
  Real estimated_sigma = 0;  // continuum estimate for the liquid-liquid strength (N/m)
  Real measured_sigma = 0;   // slope of the chosen fit (N/m)
  Real ratio = 0;            // measured / estimated
};

// Runs one drop per radius, each the scene with its first fluid disc block resized, from rest
// to the scene's end time on ExecSpace (Serial or OpenMP), and fits the Laplace law. The scene
// should damp the start (time.relax_time, time.relax_damping: the lattice disc first
// contracts and rings) and leave some free time after it; laplace_drop.toml does.
// Throws std::invalid_argument when the scene has no fluid disc block or no pair force, a drop
// does not fit the domain, or no sample falls before the end time.
template <class ExecSpace>
SigmaCalibration calibrate_surface_tension(const Scene& scene,
                                           const CalibrationSettings& settings = {});

}  // namespace capsph
