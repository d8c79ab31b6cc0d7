#pragma once
// The study's results: one row per run (study.csv), one power-law fit per direction with and
// without the interfacial force (fits.csv), and a human-readable summary (summary.txt, also
// printed). Every file is written atomically and starts with the run metadata (scene, the
// study's resolved settings, code version, backend) as in output/run_info.hpp.
#include "output/run_info.hpp"
#include "study/power_law_fit.hpp"
#include "study/run_analysis.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace capsph {

struct StudyRunResult {
  StudyRun run;
  bool completed = false;   // a completed run record (now or reused)
  bool reused = false;      // not rerun: its directory already held this run
  int exit_code = 0;        // of the child, when it ran and failed
  std::string log;          // <run>/log.txt
  double wall_seconds = 0;  // of the run (its record's wall_time)
  RunMeasurement measured;

  // Ca = mu |v| / sigma with the measured contact-line speed.
  double capillary_number(const StudyConfig& c) const;
};

struct StudyFit {
  StudyDirection direction = StudyDirection::advancing;
  bool interfacial = true;
  double theta_s = 0;          // degrees, the reference angle theta_s of the fit
  double theta_s_error = 0;    // its standard error (the windows' errors in quadrature)
  std::string theta_s_source;  // "quasi_static" (creep-corrected) or "relaxed"
  double creep = 0;            // degrees the rest branch drifted over the quasi-static run
  PowerLawFit fit;
  std::vector<std::string> wrong_side;  // runs with theta_d on the wrong side of theta_s
};

// One fit per (direction, with/without) of the study over its steady, measured moving runs
// (the speeds and the quasi-static run's moving phase): sign (cos theta_s - cos theta_d) =
// A Ca^B, sign +1 advancing and -1 receding, so a point on the wrong side of theta_s is left out
// (and named) instead of entering through an absolute value. theta_s is the quasi-static run's
// angle after its hold minus the rest branch's drift over the same time (theta_end of the rest
// branch minus the relaxed angle), or the relaxed angle without a quasi-static run.
std::vector<StudyFit> fit_study(const std::vector<StudyRunResult>& results,
                                const StudyConfig& config, const RelaxedAngle& relaxed);

// Advancing minus receding theta_s for one with/without setting, with its error; valid when
// both directions have a quasi-static angle.
struct Hysteresis {
  bool interfacial = true;
  bool valid = false;
  double degrees = 0, error = 0;
};
std::vector<Hysteresis> hysteresis_of(const std::vector<StudyFit>& fits);

// The same from the slow runs while they move: the advancing minus the receding quasi-static
// run's theta_d over whole lattice periods (each less its rest drift), errors in quadrature. A
// hold keeps the phase of the stick-slip at which the move stopped; the moving windows average
// over it (docs/tube.md).
std::vector<Hysteresis> moving_hysteresis_of(const std::vector<StudyRunResult>& results);

// The study's settings as TOML (recorded as the `parameters` entry of every file).
std::string describe_study(const StudyConfig& config);

struct StudyTiming {
  double wall_seconds = 0;  // whole study
  int jobs = 1;             // allowed at once
  int max_parallel = 0;     // observed at once
  int ran = 0, reused = 0;  // runs started now / taken from earlier calls
};

std::string study_csv(const std::vector<StudyRunResult>& results, const StudyConfig& config,
                      const RunInfo& info);
std::string fits_csv(const std::vector<StudyFit>& fits, const RunInfo& info);
// warnings: study_protocol_warnings(), repeated at the end of the summary.
std::string study_summary(const std::vector<StudyRunResult>& results,
                          const std::vector<StudyFit>& fits, const StudyConfig& config,
                          const StudyTiming& timing, const std::vector<std::string>& warnings);

// Writes study.csv, fits.csv and summary.txt into `out` atomically.
void write_study_report(const std::filesystem::path& out,
                        const std::vector<StudyRunResult>& results,
                        const std::vector<StudyFit>& fits, const StudyConfig& config,
                        const StudyTiming& timing, const RunInfo& info,
                        const std::vector<std::string>& warnings);

}  // namespace capsph
