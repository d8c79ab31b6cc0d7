#pragma once
// The study file (docs/study.md): which scene the dynamic-contact-angle study runs, at which
// substrate speeds, in which directions, with and without the interfacial viscous force, and how
// each run is measured. Read with the scene reader's typed tables (scene/scene_toml.hpp), so a
// bad study file is reported like a bad scene: "file:line: key 'study.speeds[1]': expected ...",
// as a SceneError (exit code 2), before anything runs or is written.
#include <string>
#include <vector>

namespace capsph {

enum class StudyDirection { advancing, receding };  // substrate up (+y) / down (-y)
const char* direction_name(StudyDirection d);

// A slow move over the study's travel, then rest: the angle the contact line keeps at rest after
// advancing or receding (the quasi-static angle theta_s of the fit for that direction), with the
// rest state's own creep over the same time removed by a rest branch (study_plan.hpp).
struct QuasiStaticSettings {
  bool enabled = false;
  double speed = 0;  // m/s (the protocol: at most max_quasi_static_speed)
  double hold = 0;   // s of rest after the move
  // One rest branch for every `interfacial` setting (with the first one) instead of one each:
  // at rest the interfacial force has no relative velocity to act on (docs/study.md).
  bool one_rest_branch = false;
};

// The slowest substrate a quasi-static run may use (m/s): 0.3 mm/s.
inline constexpr double max_quasi_static_speed = 3e-4;
// Every run moves the contact line at least this many lattice spacings, so that pinning at the
// scale of the solid lattice can show.
inline constexpr double min_travel_spacings = 4;

// How a moving run's theta_d window is judged steady (docs/study.md, "Measurement (per run)"):
// - trend: the least-squares trend through the means of the window's lattice periods changes
//   theta by less than the tolerance over the window;
// - halves: the window is two halves of `steady_half_travel` lattice spacings of travel each,
//   ending at the end of the motion, and the halves' means agree within the tolerance. A swing
//   of the meniscus no longer than a half (the gripping wall's, about 4 L0, docs/tube.md) reads
//   as steady, where the trend over the same window depends on the swing's phase; a drift does
//   not. A run whose constant-speed part is shorter than the two halves is not steady.
enum class SteadyTest { trend, halves };

struct StudyConfig {
  std::string file;                 // the study file, as given
  std::string name;                 // names nothing on disk; printed and recorded
  std::string scene;                // the base scene, resolved against the study file's directory
  int jobs = 0;                     // concurrent runs; 0 = the number of cores
  int threads = 1;                  // --threads of every run
  std::vector<std::string> probes;  // contact-angle probes: series columns theta_<probe>, ...
  int motion = 0;                   // index of the [[motion]] that moves the substrate
  double viscosity = 0;             // mu (Pa s) of Ca = mu |v| / sigma
  double surface_tension = 0;       // sigma (N/m)
  double relax = 0;                 // s at rest before the substrate moves
  double ramp = 0;                  // s, linear ramp of the substrate velocity
  std::vector<double> speeds;       // m/s, substrate speed magnitudes
  double travel = 0;        // m of substrate travel of every run (>= min_travel_spacings L0)
  double speed_travel = 0;  // m of the speed runs (>= travel): their meniscus may need longer
  std::vector<StudyDirection> directions;
  std::vector<bool> interfacial;  // with (true) / without (false) the interfacial viscous force
  QuasiStaticSettings quasi_static;
  std::string slip_probe;         // a [[velocity_profile]] probe: the slip length per run
  std::vector<std::string> set;   // --set overrides of the scene for every run and the relaxation
  double window = 0;              // s: every angle is the mean over a window this long
  double steady_tolerance = 2.0;  // degrees: allowed change over the window (steady_test)
  SteadyTest steady_test = SteadyTest::trend;
  int steady_half_travel = 4;  // lattice spacings of travel in each half (SteadyTest::halves)
};

// Reads and checks a study file. Throws SceneError naming the file, the line and the key.
StudyConfig read_study_file(const std::string& path);

}  // namespace capsph
