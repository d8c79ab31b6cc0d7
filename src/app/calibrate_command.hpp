#pragma once
// `capsph calibrate SCENE`: the surface-tension calibration of a pair-force set-up from Laplace
// drops (calibration/calibration_sigma.hpp), or with --contact-angle the static contact angle
// against the liquid-solid strength from sessile drops (calibration/calibration_theta.hpp), written
// to a calibration file that is reused while its inputs (resolved scene, radii or ratios and
// branch, code version) are unchanged.
//
// A scene with no fluid disc but a solid (a sessile scene) selects the
// contact-angle calibration by itself:
//   capsph calibrate cases/sessile_drop.toml [--ratios 0.25,0.5,0.8,0.95] [--branch both]
#include "core/backend.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace capsph {

struct CalibrateArguments {
  std::string scene;
  std::vector<std::string> overrides;
  std::vector<double> radii;  // m; empty: the calibration's default (12, 18, 24 spacings)
  std::string out;            // calibration file; default output/calibration/<scene name>.toml
  Backend backend = Backend::openmp;
  bool force = false;  // recompute even when the file matches the inputs
  // Contact angle (--contact-angle): ratios s_ls/s_ll (empty: 0.25, 0.5, 0.8, 0.95) and the
  // branch: "advancing" (default), "receding" or "both" (fit on advancing, receding reported).
  bool contact_angle = false;
  std::vector<double> ratios;
  std::string branch;
  // Default file: output/calibration/<scene name>_theta.toml.
};

// Returns the process exit code. Surface tension: 0 (the fit is a line through the origin:
// intercept within 5 % and residuals within 2 % of the smallest jump), 1 otherwise. Contact
// angle: 0 when every run reached a steady angle and the angle falls as the ratio grows (the
// relation can be inverted), 1 otherwise (the file is written either way).
int calibrate_command(const CalibrateArguments& args, std::ostream& out);

}  // namespace capsph
