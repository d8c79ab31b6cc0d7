#pragma once
// What one run of the study measured, from its time series (docs/method.md §6, docs/study.md).
// Every angle is a mean over a window of the study's `window` seconds, or, in motion, of whole
// stick-slip periods at least that long (StudyRun::lattice_period), so that every phase of the
// contact line's slip over the solid lattice counts alike:
//   theta      the dynamic angle over the last window of the moving phase (with its spread and
//              steadiness), and its standard error from block averages (a block per period);
//   line speed the least-squares slope of the contact height over the second half of the
//              constant-speed part of the motion (longer than a window: a slow line moves
//              little in one);
//   theta_end  the angle over the last window of the run: the hold of a quasi-static run, the
//              end of a rest branch;
//   slip       the slip length from the study's velocity-profile probe over the theta window.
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
  double theta_static = 0;     // degrees: the shared rest state's (set by the study)
  WindowStatistics theta;      // theta_d over the last window of the moving phase
  double theta_error = 0;      // standard error of theta.mean (block averages)
  double line_speed = 0;       // m/s (signed: + up)
  WindowStatistics theta_end;  // over the last window of the run
  double theta_end_error = 0;
  double u_wall = 0, u_centre = 0;  // mean slip-probe velocities over the theta window (m/s)
  double slip_length = 0;           // m (inf: a plug; NaN: no slip probe)
  // degrees: the rest branch's own drift over the theta window (its mean there minus the
  // relaxed angle), removed from theta_d in the fit as the hold's is from theta_s; 0 without a
  // rest branch (set by the study).
  double creep = 0;
};

// The probe-mean angle and contact height per usable row (rows where every probe measured).
struct ProbeSeries {
  std::vector<double> time, theta, contact_y;
};
ProbeSeries probe_series(const SeriesTable& series, const std::vector<std::string>& probes);

// The standard error of the mean of the values in [begin, end], from `blocks` consecutive block
// means (neighbouring rows of a series are correlated, so the rows' own spread over sqrt(n)
// would understate it); 0 with fewer than two rows per block.
double block_standard_error(const std::vector<double>& t, const std::vector<double>& value,
                            double begin, double end, int blocks = 4);

RunMeasurement analyse_run(const SeriesTable& series, const StudyRun& run,
                           const StudyConfig& config);

// The probe-mean angle of a run's series over [begin, end] (NaN without a row there): a rest
// branch's angle over another run's window, its creep.
double mean_probe_angle(const SeriesTable& series, const std::vector<std::string>& probes,
                        double begin, double end);

// The angle of the shared rest state: the last window of the relaxation, and its error.
struct RelaxedAngle {
  WindowStatistics theta;
  double error = 0;
};
RelaxedAngle analyse_relaxation(const SeriesTable& series, const StudyConfig& config);

}  // namespace capsph
