#pragma once
// Continuum estimates of what a pair force produces (docs/method.md sections 3 and 8,
// docs/capillary.md): the surface tension sigma = -(n^2/3) s int r^3 F(r) dr and the cohesive
// virial pressure of a uniform liquid with pair correlation 1 at the lattice density
// n = 1/L0^2, and the strength that gives a physical sigma once a Laplace-drop calibration
// (calibration/calibration_sigma.hpp) has measured how far the particles depart from them.
// Pure functions of the scene's [pair_force]: the scene reader uses them for
// `surface_tension` entries.
#include "scene/pair_force.hpp"

namespace capsph {

// Throws std::invalid_argument when the pair force has no range.
void check_pair_force(const PairForce& pair_force);

// Continuum estimates for a pair force of strength `strength` (N/m) at n = 1/spacing^2:
// surface tension (N/m) and cohesive virial pressure (P_vir = (pi n^2/2) s int r^2 F dr, Pa;
// negative for a cohesive force), by quadrature of the shape as coded in
// kernels/forces/pair_force_shapes.hpp. For the cosine: sigma = 0.04757 n^2 s h_p^4,
// P_vir = -6.38 sigma / h_p.
Real continuum_surface_tension(const PairForce& pair_force, Real spacing, Real strength);
Real continuum_virial_pressure(const PairForce& pair_force, Real spacing, Real strength);

// The continuum surface tension of the strongest pair of the scene (largest |s|), as a magnitude:
// the sigma of the capillary time-step limit (core/time_step.hpp).
Real strongest_continuum_surface_tension(const PairForce& pair_force, Real spacing);

// The liquid-liquid strength s (N/m) whose measured surface tension is sigma (N/m), at a
// shape, range, kernel and spacing whose calibration ratio (measured / estimated) is `ratio`.
Real strength_for_surface_tension(Real sigma, const PairForce& pair_force, Real spacing,
                                  Real ratio);

}  // namespace capsph
