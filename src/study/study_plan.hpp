#pragma once
// The runs of a study: every (direction, with/without the interfacial force, speed), plus one
// quasi-static run per (direction, with/without) and one rest branch per with/without, each an
// ordinary `capsph run` of the base scene with `--set` overrides that place the substrate's motion
// and the end time (docs/study.md).
//
// Timeline of a run: the scene relaxes at rest for `relax` seconds (once, in the run "relax":
// every other run starts from its final checkpoint with `capsph run --start-from`, so the
// relaxation is paid once and every speed leaves the same rest state), then the substrate moves at
// +-speed (after a linear ramp) for T = travel/speed + ramp/2 (the ramp covers only half its
// length), so every run moves it `travel`, at least 4 lattice spacings; then it stops. A
// quasi-static run then holds still for `hold`. A rest branch keeps the substrate still for as
// long as the quasi-static run lasts: the drift of the rest state's own angle over that time,
// which the quasi-static angle is corrected by.
#include "study/study_file.hpp"

#include <string>
#include <vector>

namespace capsph {

struct StudyRun {
  std::string name;  // directory name under <out>/runs
  StudyDirection direction = StudyDirection::advancing;
  bool interfacial = true;
  bool quasi_static = false;
  bool rest = false;        // a rest branch: no motion (speed 0), as long as the quasi-static run
  double speed = 0;         // substrate speed magnitude (m/s)
  double motion_start = 0;  // s (= relax)
  double motion_stop = 0;   // s, the end of the moving phase
  double end = 0;           // s, the end of the run (motion_stop, or + hold)
  double slip_half_width = 0;  // m, half the distance between the slip probe's faces
  // The theta_d window: `window_periods` whole stick-slip periods L0 / speed of the contact line
  // on the solid lattice, the fewest (at least 2) that are as long as the study's window and fit
  // the constant-speed part; lattice_period 0 (a rest branch, or no 2 periods fit): the study's
  // window as it is.
  double lattice_period = 0;  // s
  int window_periods = 0;
  // The halves test (SteadyTest::halves): the window is its two halves; false there when the
  // constant-speed part cannot hold them (the run is then not steady).
  bool judged_by_halves = false;
  std::vector<std::string> overrides;  // --set key=value
};

// The runs in a fixed order (directions, then with/without, then quasi-static and the speeds as
// listed; then the rest branches). Needs the base scene's motion, interfacial tables, probes and
// spacing: throws SceneError naming the study file's key when the scene cannot do what the study
// asks (no such [[motion]] or probe, interfacial runs without [[interfacial_viscosity]], a
// relaxation that lasts into the motion, a travel under 4 lattice spacings, a window longer than
// a phase it averages).
std::vector<StudyRun> plan_study(const StudyConfig& config);

// What makes the study fall short of the protocol of docs/study.md, one sentence each: a travel
// under 4 lattice spacings, no quasi-static run or one faster than 0.3 mm/s, speeds spanning less
// than two decades. Printed and written to the summary; the study runs anyway.
std::vector<std::string> study_protocol_warnings(const StudyConfig& config);

// Whether `run`, a rest branch, measures the creep of the runs with the interfacial setting
// `interfacial`: those of its own setting, or of every setting under rest_branches = "one".
inline bool rest_branch_serves(const StudyConfig& config, const StudyRun& run, bool interfacial) {
  return run.rest && (config.quasi_static.one_rest_branch || run.interfacial == interfacial);
}

// The shared relaxation: the base scene at rest until `relax`, the interfacial force as the
// scene has it (it only slows the approach to rest: the walls do not move).
StudyRun plan_relaxation(const StudyConfig& config);

}  // namespace capsph
