#include "calibration/scene_calibration.hpp"

#include "calibration/calibration_theta.hpp"
#include "scene/pair_force.hpp"
#include "scene/scene_reader.hpp"
#include "scene/scene_toml.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace capsph {

void apply_scene_calibrations(Scene& scene) {
  const PairForce* in_scene = pair_force_of(scene);
  if (!in_scene || in_scene->uncalibrated.empty()) return;
  PairForce pf = *in_scene;
  const std::size_t n = scene.materials.size();
  for (const ContactAngleStrength& angle : pf.uncalibrated) {
    const std::size_t a = static_cast<std::size_t>(angle.liquid);
    const std::size_t b = static_cast<std::size_t>(angle.solid);
    const Real s_ll = pf.strength[a * n + a];
    ThetaCalibration cal;
    try {
      cal = read_theta_calibration(angle.calibration);
    } catch (const std::invalid_argument& err) {
      throw make_scene_error(angle.calibration_where, err.what(), angle.calibration_override);
    }
    if (std::fabs(cal.liquid_strength - s_ll) > 1e-3 * s_ll)
      throw make_scene_error(angle.angle_where,
                             "the calibration " + angle.calibration + " was made for s_ll = " +
                                 detail::format_real(cal.liquid_strength) +
                                 " N/m, the scene's is " + detail::format_real(s_ll) +
                                 " N/m: recalibrate with this liquid",
                             angle.angle_override);
    Real s_ls = 0;
    try {
      s_ls = strength_for_contact_angle(cal, angle.degrees, s_ll);
    } catch (const std::invalid_argument& err) {
      throw make_scene_error(angle.angle_where, err.what(), angle.angle_override);
    }
    pf.strength[a * n + b] = pf.strength[b * n + a] = s_ls;
  }
  pf.uncalibrated.clear();
  set_pair_force(scene, std::move(pf));
}

Scene read_calibrated_scene(const std::string& path, const std::vector<std::string>& overrides) {
  Scene scene = read_scene(path, overrides);
  apply_scene_calibrations(scene);
  return scene;
}

}  // namespace capsph
