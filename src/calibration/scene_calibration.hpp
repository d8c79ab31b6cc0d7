#pragma once
// The calibration step between reading a scene and running it. The scene reader is pure: a
// strength asked for as a contact angle ([[pair_force.strength]] with contact_angle and
// calibration, docs/scene_reference.md) is checked and left pending there
// (PairForce::uncalibrated, scene/pair_force.hpp); this step reads each calibration file
// (calibration_theta.hpp) and sets the strength from it. Whoever runs or records a scene
// (the program's commands, the trade-off table's staleness check) calibrates it first.
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace capsph {

// Sets s_ls = s_ll x the calibration's ratio for the angle, for every pending entry, and
// empties PairForce::uncalibrated. Throws SceneError naming the scene's file, line and key
// (`calibration` for a file that cannot be used, `contact_angle` for a calibration made for
// another s_ll or an angle outside its measured range).
void apply_scene_calibrations(Scene& scene);

// read_scene() and then apply_scene_calibrations(): the scene as it runs.
Scene read_calibrated_scene(const std::string& path,
                            const std::vector<std::string>& overrides = {});

}  // namespace capsph
