#pragma once
// Measurements of a free drop (the square droplet, Laplace drops, drop oscillation: docs/method.md
// sections 6 and 8) on a host copy of the particle state. docs/capillary.md explains each one
// and the choices behind it.
//
//  - centre: the mass-weighted mean of the fluid particles (the drop must not straddle a
//    periodic seam);
//  - equivalent radii: from the area, R_area = sqrt(M / (pi rho_core)) with M the fluid mass and
//    rho_core the mean density of the core (this is N L0^2 rho0 / rho_core, the equimolar
//    radius), and from an algebraic circle fit to the interface particles;
//  - circularity: min/max over angle bins of R(theta), the largest particle distance in the bin,
//    and the Fourier modes of R(theta) (modes[4] measures a square's corners);
//  - interior pressure for Laplace: the mean EOS pressure of the core (outside is vacuum, so
//    this is the jump), and the mean total mechanical pressure of the core, from the virial of
//    the SPH pressure forces and the pair forces acting on core particles;
//  - peak spurious velocity, max |u| of the fluid, as the capillary number mu |u|max / sigma;
//  - deformation (Ixx - Iyy)/(Ixx + Iyy) of the second moments, for the mode-2 oscillation.
#include "analysis/circle_fit.hpp"
#include "analysis/line_fit.hpp"
#include "scene/scene.hpp"
#include "state/particle_state.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace capsph {

struct DropOptions {
  // Interface particles: kernel-weighted fluid number density below this fraction of a full
  // lattice's (analysis/interface_particles.hpp).
  Real interface_fraction = 0.8;
  // Angle bins of R(theta) for the circularity; fewer are used when the interface has fewer
  // than three particles per bin.
  int angle_bins = 36;
  // The core, where the interior pressure and density are averaged: particles closer to the
  // centre than core_fraction R. Keep R (1 - core_fraction) above the interface zone, the larger
  // of the kernel support and the pair-force range.
  Real core_fraction = 0.5;
};

struct DropMeasurement {
  std::size_t particles = 0;  // fluid particles
  Real mass = 0;              // fluid mass per unit depth (kg/m)
  Real cx = 0, cy = 0;        // centre of mass (m)

  Real core_density = 0;     // mean rho of the core (kg/m^3)
  Real mean_density = 0;     // mean rho of all fluid particles (deficient near the surface)
  Real radius_area = 0;      // sqrt(M / (pi core_density)) (m)
  Real radius_gyration = 0;  // sqrt(<|r - c|^2>) (m); a disc of radius R has R / sqrt(2)

  Circle interface_circle;  // fit to the interface particles (centres: ~L0/2 inside the edge)
  std::size_t interface_particles = 0;

  int angle_bins = 0;
  Real radius_min = 0, radius_max = 0;  // min and max over bins of R(theta) (m)
  Real circularity = 0;                 // radius_min / radius_max
  // Shape modes of R(theta) over the bins: modes[n] = |sum_b R_b e^{i n theta_b}| / sum_b R_b
  // (n = 1..6; modes[0] = 1). A square has modes[4] = 0.075, a lattice disc of 10-20 L0 < 0.003.
  std::array<Real, 7> modes{};

  std::size_t core_particles = 0;
  Real core_pressure = 0;         // mean EOS pressure of the core (Pa): the Laplace jump
  Real core_virial_pressure = 0;  // mean total mechanical pressure of the core (Pa)

  Real max_speed = 0;              // max |u| of the fluid (m/s)
  Real deformation = 0;            // (Ixx - Iyy)/(Ixx + Iyy), second moments about the centre
  Real deformation_magnitude = 0;  // sqrt((Ixx - Iyy)^2 + 4 Ixy^2)/(Ixx + Iyy)
};

// Measures the fluid of `state` as one drop. The scene gives the spacing, the kernel, the
// domain and the pair force (for the virial pressure). Throws std::invalid_argument without
// fluid particles.
DropMeasurement measure_drop(const ParticleState<Kokkos::HostSpace>& state, const Scene& scene,
                             const DropOptions& options = {});

// Peak spurious velocity as a capillary number, mu |u|max / sigma.
inline Real spurious_capillary_number(const DropMeasurement& m, Real viscosity, Real sigma) {
  return viscosity * m.max_speed / sigma;
}

// Mean of a set of measurements of one drop (time averaging); the centre, radii, pressures,
// speeds and deformations are averaged, max_speed is the largest.
DropMeasurement average(const std::vector<DropMeasurement>& samples);

// Laplace law in 2D, P_in - P_out = sigma / R: fits the jump against 1/R; the slope is the
// measured sigma (N/m), the intercept the jump at infinite radius.
LineFit fit_laplace(const std::vector<Real>& radius, const std::vector<Real>& jump);

// Period of an oscillating signal from its crossings of `level` (linear interpolation between
// samples): twice the mean time between successive crossings. 0 with fewer than 2 crossings.
Real period_from_crossings(const std::vector<Real>& time, const std::vector<Real>& signal,
                           Real level = 0);

// Least-squares fit of s(t) = offset + exp(-decay (t - t0)) (a cos w (t - t0) + b sin w (t - t0))
// (t0 the first time): linear in (offset, a, b) for given (w, decay), which are found by a grid
// search refined three times. The offset absorbs a slowly settling mean (a drop that keeps a
// little of its initial deformation), which biases zero crossings. The search brackets the
// period within [0.5, 2] of the crossing estimate. valid = false with fewer than 8 samples or
// no crossing estimate.
struct DampedOscillation {
  Real period = 0, decay_rate = 0, offset = 0, amplitude = 0;
  Real rms_residual = 0;
  bool valid = false;
};
DampedOscillation fit_damped_oscillation(const std::vector<Real>& time,
                                         const std::vector<Real>& signal);

}  // namespace capsph
