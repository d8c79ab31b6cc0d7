#pragma once
// The pairwise inter-particle force's parameters (docs/method.md section 3): short-range
// repulsion, long-range attraction, F(r) > 0 repelling, between fluid-fluid and fluid-solid
// pairs. The scene's [pair_force] term (scene/pair_force_term.cpp) owns them; the analyses that
// need them (calibrations, the drop virial, the continuum estimates) ask the scene through
// pair_force_of().
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace capsph {

enum class PairForceShape { cosine, spline };

// A liquid-solid strength asked for as a contact angle ([[pair_force.strength]] with
// contact_angle and calibration): the reader checks the entry and leaves s_ab NaN; the
// calibration step (apply_scene_calibrations, calibration/scene_calibration.hpp) reads the
// calibration file and sets it, so reading a scene reads no calibration.
struct ContactAngleStrength {
  int liquid = 0, solid = 0;  // materials a and b of the entry
  Real degrees = 0;
  std::string calibration;  // the calibration file (a relative one resolved against the scene's)
  // The two keys, for messages as the reader gives them: file, line, dotted key, and the
  // `--set` override that gave the value ("": the scene file).
  SourceLocation angle_where, calibration_where;
  std::string angle_override, calibration_override;
};

struct PairForce {
  PairForceShape shape = PairForceShape::cosine;
  Real range = 0;              // interaction range h_p (m), independent of the kernel's h
  std::vector<Real> strength;  // s_ab (N/m) for materials a, b: materials.size()^2, symmetric
  // Spline shape F = s [A psi(r, ratio h_p) - B psi(r, h_p)] (Kordilla / Tartakovsky-Panchenko).
  Real spline_repulsion = 1.303, spline_attraction = 1, spline_ratio = 0.85;
  Real calibration_ratio = 1;  // measured / continuum sigma, used for surface_tension entries
  std::vector<ContactAngleStrength> uncalibrated;  // angles still to calibrate (empty once done)
  SourceLocation where;
};

// The scene's pair force; null when it has none ([pair_force] absent or shape = "none").
const PairForce* pair_force_of(const Scene& scene);

// Gives the scene this pair force, in place of the one it had: the calibration step and the
// calibrations set strengths this way, and tests build scenes with it.
void set_pair_force(Scene& scene, PairForce pair_force);

}  // namespace capsph
