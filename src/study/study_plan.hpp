#pragma once
// The runs of a study: every (direction, with/without the interfacial force, speed), plus one
// quasi-static run per (direction, with/without), each an ordinary `capsph run` of the base scene
// with `--set` overrides that place the substrate's motion and the end time.
//
// Timeline of a run: the scene relaxes at rest for `relax` seconds (once, in the run "relax":
// every other run starts from its final checkpoint with `capsph run --start-from`, so the
// relaxation is paid once and every speed leaves the same rest state), then the substrate moves at
// +-speed (after a linear ramp) for T = travel/speed + ramp/2 (the ramp covers only half its
// length; T capped at max_move_time), then stops. A quasi-static run then holds still for `hold`.
#include "study/study_file.hpp"

#include <string>
#include <vector>

namespace capsph {

struct StudyRun {
  std::string name;  // directory name under <out>/runs
  StudyDirection direction = StudyDirection::advancing;
  bool interfacial = true;
  bool quasi_static = false;
  double speed = 0;        // substrate speed magnitude (m/s)
  double motion_start = 0; // s (= relax)
  double motion_stop = 0;  // s, the end of the moving phase
  double end = 0;          // s, the end of the run (motion_stop, or + hold)
  std::vector<std::string> overrides;  // --set key=value
};

// The runs in a fixed order (directions, then with/without, then quasi-static and the speeds as
// listed). Needs the base scene's motion and interfacial tables: throws SceneError naming the
// study file's key when the scene cannot do what the study asks (no such [[motion]], interfacial
// runs without [[interfacial_viscosity]], a relaxation that lasts into the motion).
std::vector<StudyRun> plan_study(const StudyConfig& config);

// The shared relaxation: the base scene at rest until `relax`, the interfacial force as the
// scene has it (it only slows the approach to rest: the walls do not move).
StudyRun plan_relaxation(const StudyConfig& config);

}  // namespace capsph
