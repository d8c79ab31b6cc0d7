#include "study/run_analysis.hpp"


#include <cmath>

namespace capsph {

ProbeSeries probe_series(const SeriesTable& series, const std::vector<std::string>& probes) {
  const std::vector<double>& time = series.column("time");
  std::vector<const std::vector<double>*> theta, y, points;
  for (const std::string& p : probes) {
    theta.push_back(&series.column("theta_" + p));
    y.push_back(&series.column("contact_y_" + p));
    points.push_back(series.has("fit_points_" + p) ? &series.column("fit_points_" + p) : nullptr);
  }
  ProbeSeries out;
  for (std::size_t i = 0; i < time.size(); ++i) {
    double sum_theta = 0, sum_y = 0;
    bool usable = true;
    for (std::size_t k = 0; k < probes.size() && usable; ++k) {
      usable = std::isfinite((*theta[k])[i]) && std::isfinite((*y[k])[i]) &&
               (!points[k] || (*points[k])[i] > 0);
      sum_theta += (*theta[k])[i];
      sum_y += (*y[k])[i];
    }
    if (!usable) continue;
    const double n = static_cast<double>(probes.size());
    out.time.push_back(time[i]);
    out.theta.push_back(sum_theta / n);
    out.contact_y.push_back(sum_y / n);
  }
  return out;
}

RunMeasurement analyse_run(const SeriesTable& series, const StudyRun& run,
                           const StudyConfig& config) {
  RunMeasurement m;
  ProbeSeries s;
  try {
    s = probe_series(series, config.probes);
  } catch (const SeriesError& e) {
    m.note = e.what();
    return m;
  }
  const double w = config.steady_window, tol = config.steady_tolerance;
  const WindowStatistics relaxed =
      window_statistics(s.time, s.theta, run.motion_start * (1 - w), run.motion_start, tol);
  m.theta_static = relaxed.mean;
  const double moving = run.motion_stop - run.motion_start;
  m.theta = window_statistics(s.time, s.theta, run.motion_stop - w * moving, run.motion_stop, tol);
  const WindowStatistics height = window_statistics(s.time, s.contact_y, m.theta.begin,
                                                    m.theta.end, tol);
  m.line_speed = height.slope;
  if (run.quasi_static)
    m.theta_rest = window_statistics(s.time, s.theta, run.end - w * (run.end - run.motion_stop),
                                     run.end, tol);
  if (relaxed.samples == 0 || m.theta.samples < 3 || (run.quasi_static && m.theta_rest.samples == 0)) {
    m.note = series.file() + ": too few rows with a measured angle in the windows (relaxed " +
             std::to_string(relaxed.samples) + ", moving " + std::to_string(m.theta.samples) +
             (run.quasi_static ? ", hold " + std::to_string(m.theta_rest.samples) : "") +
             "): lower output.series_interval or widen study.steady.window";
    return m;
  }
  m.measured = true;
  return m;
}

}  // namespace capsph
