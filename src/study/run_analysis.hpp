#pragma once
// What one run of the study measured, from its time series (physics.md section 6):
//   theta_s  static angle: mean over the last `window` fraction of the relaxation at rest;
//   theta_d  dynamic angle: mean, spread and steadiness over the last `window` fraction of the
//            moving phase;
//   v        contact-line speed: least-squares slope of contact_y over that same window;
//   theta_rest (quasi-static runs) the angle at rest over the last `window` fraction of the hold.
// The run's angle in a row is the mean over the probes, taken only from rows where every probe
// measured one (fit_points_<probe> > 0), so a probe that drops out does not shift the mean.
#include "study/series_table.hpp"
#include "study/steady_angle.hpp"
#include "study/study_plan.hpp"

#include <string>
#include <vector>

namespace capsph {

struct RunMeasurement {
  bool measured = false;  // false: `note` says why (missing columns, no row in a window)
  std::string note;
  double theta_static = 0;      // degrees
  WindowStatistics theta;       // theta_d over the moving window
  double line_speed = 0;        // m/s (signed: + up)
  WindowStatistics theta_rest;  // quasi-static runs: the hold's window
};

// The probe-mean angle and contact height per usable row (rows where every probe measured).
struct ProbeSeries {
  std::vector<double> time, theta, contact_y;
};
ProbeSeries probe_series(const SeriesTable& series, const std::vector<std::string>& probes);

RunMeasurement analyse_run(const SeriesTable& series, const StudyRun& run,
                           const StudyConfig& config);

}  // namespace capsph
