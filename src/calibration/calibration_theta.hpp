#pragma once
// Static contact-angle calibration from sessile drops (docs/method.md sections 3, 4 and 7;
// docs/sessile.md).
//
// Young-Dupre with equal densities and shapes, cos theta = 2 s_ls/s_ll - 1, is only a starting
// point: the Monaghan-Kajtar wall repulsion competes with the adhesion, and below 90 degrees the
// lattice pins the contact line, so a drop that spreads (advancing) stops at a larger angle than
// a film that retracts (receding; 15-20 degrees apart, docs/sessile.md). calibrate_contact_angle()
// measures the relation: for each ratio s_ls/s_ll it runs the sessile scene from a 90-degree
// rectangle (advancing) and optionally from a flat film of the same area (receding) until the
// angle is steady, measures it on both contact lines (quadratic fit of the liquid indicator's
// level set, contact_angle.hpp) and by the cap formula tan(theta/2) = 2H/L, and fits cos theta
// against the ratio. strength_for_contact_angle() inverts the fit for a scene that asks for an
// angle; read_theta_calibration() reads the file `capsph calibrate --contact-angle` writes.
#include "analysis/contact_angle.hpp"
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace capsph {

enum class ThetaBranch { advancing, receding };
const char* branch_name(ThetaBranch branch);
// "advancing" or "receding"; throws std::invalid_argument otherwise.
ThetaBranch parse_branch(const std::string& name);

struct ThetaCalibrationSettings {
  // s_ls/s_ll; empty: 0.25, 0.5, 0.8, 0.95.
  std::vector<Real> ratios;
  bool advancing = true;  // run from the scene's rectangle (initial angle 90)
  bool receding = false;  // run from a film of the same area, twice as wide and half as high
  ThetaBranch branch = ThetaBranch::advancing;  // the branch the fit uses
  // The run stops when the angle's least-squares trend over the last `steady_window` seconds
  // changes it by less than `steady_tolerance` degrees (and its samples span no more than
  // 3 tolerances), or at `max_time`. Samples every `sample_interval` seconds.
  Real sample_interval = 2.5e-4;
  Real steady_window = 3e-3;
  Real steady_tolerance = 0.5;
  Real max_time = 20e-3;
  // Fit window of measure_contact_angle (m from the wall); 0: 2h and 5h. `far` must stay below
  // half the distance to the other contact line (the fit takes traced points within 2 far of
  // the contact line): 8h would reach across a 120-degree drop of 0.5 mm^2.
  ContactLineWindow window{0, 0};
};

// One angle measurement of a sessile drop.
struct SessileAngle {
  Real left = 0, right = 0;  // measure_contact_angle on each contact line (degrees; 0: invalid)
  Real fitted = 0;           // mean of the valid ones (the cap angle when neither is)
  Real cap = 0;              // 2 atan(2H/L), H = max y + L0/2, L = lowest row width + L0
  bool valid = false;        // at least one contact line was measured
};

// The wall the drop sits on: the top row of the solid particles, and its surface L0/2 above.
struct SessileWall {
  Real top_row = 0;   // y of the highest solid particle (m)
  Real surface = 0;   // top_row + L0/2
  Real column_x = 0;  // x of one solid particle of the top row (the lattice's columns)
};

SessileWall find_sessile_wall(const ParticleState<Kokkos::HostSpace>& state, Real spacing);
SessileAngle measure_sessile_angle(const ParticleState<Kokkos::HostSpace>& state,
                                   const Scene& scene, const SessileWall& wall,
                                   const ContactLineWindow& window);

struct SessileRun {
  ThetaBranch start = ThetaBranch::advancing;
  Real ratio = 0;                    // s_ls/s_ll
  Real strength = 0;                 // s_ls (N/m)
  SessileAngle final_angle;          // means over the steady window
  Real left_std = 0, right_std = 0;  // spread over the window (degrees)
  bool steady = false;               // stopped by the criterion (false: by max_time)
  Real time = 0;                     // s simulated
  long steps = 0;
  Real wall_seconds = 0;
  // The wall test: the lowest fluid particle over every step, and its distance from the top
  // solid row (m; > 0: no fluid particle crossed the wall); and the smallest distance of a fluid
  // particle from a top-row solid over every step (m; >= L0/2: none inside a solid's own lattice
  // cell; a particle in the hollow between two surface solids, at the wall face, is 0.71 L0 off).
  Real min_fluid_y = 0;
  Real min_gap = 0;
  Real min_solid_distance = 0;
  Real max_speed = 0;  // largest fluid |u| of the final state (m/s)
};

// cos theta against s_ls/s_ll: measured points and the least-squares line through them.
struct ThetaFit {
  ThetaBranch branch = ThetaBranch::advancing;
  std::vector<Real> ratios, degrees;  // increasing ratios
  Real slope = 0, intercept = 0;      // cos theta = intercept + slope * ratio
  Real rms_residual = 0;              // of cos theta
  Real max_residual_degrees = 0;      // largest |theta_line - theta| over the points
};

// The straight line and its residuals; throws std::invalid_argument for < 2 points.
ThetaFit fit_theta(ThetaBranch branch, const std::vector<Real>& ratios,
                   const std::vector<Real>& degrees);

struct ThetaCalibration {
  std::string file;  // where it was read from (for errors), empty when computed
  std::string inputs_fingerprint;
  ThetaBranch branch = ThetaBranch::advancing;  // the branch scenes get
  Real liquid_strength = 0;                     // s_ll of the calibration (N/m)
  std::vector<SessileRun> runs;                 // computed only (the file keeps the table)
  // The table: per ratio (increasing) the angle of each branch (-1: not measured).
  std::vector<Real> ratios, advancing, receding, advancing_cap, receding_cap;
  ThetaFit fit;    // of `branch`
  ThetaFit other;  // of the other branch when both were run (empty ratios otherwise)
  bool has(ThetaBranch b) const;
};

// Runs the scene once per ratio and start. The scene needs one fluid block (a rectangle on the
// wall: cases/sessile_drop.toml), a solid block or wall below it, a pair force with a liquid
// strength s_ll and repulsive walls. The liquid-solid strength is set to ratio * s_ll.
// Throws std::invalid_argument for a scene it cannot use.
template <class ExecSpace>
ThetaCalibration calibrate_contact_angle(const Scene& scene,
                                         const ThetaCalibrationSettings& settings = {});

// The s_ls (N/m) that gives `degrees` on the branch (default: the calibration's own) for a
// liquid strength s_ll: piecewise-linear interpolation of cos theta between the measured
// points, times s_ll. Throws std::invalid_argument naming the file and the key
// `contact_angle` when the angle is outside the calibrated range or the branch was not run.
Real ratio_for_contact_angle(const ThetaCalibration& cal, Real degrees, ThetaBranch branch);
Real ratio_for_contact_angle(const ThetaCalibration& cal, Real degrees);
Real strength_for_contact_angle(const ThetaCalibration& cal, Real degrees, Real s_ll);

// The file `capsph calibrate --contact-angle` writes (TOML) and its reader. The reader checks
// everything a scene relies on and throws std::invalid_argument with "FILE: key: what was
// expected": syntax, missing keys, types, kind = "contact_angle", the fingerprint of the
// recorded inputs, a non-empty table with increasing ratios in (0, inf) and angles in [0, 180].
std::string theta_calibration_toml(const ThetaCalibration& cal, const std::string& inputs,
                                   const std::string& backend);
ThetaCalibration read_theta_calibration(const std::string& path);

// FNV-1a of the inputs' text, 16 hex digits (a stable fingerprint, not a security hash).
std::string inputs_fingerprint(const std::string& text);

}  // namespace capsph
