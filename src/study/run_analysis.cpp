#include "study/run_analysis.hpp"

#include <cmath>
#include <limits>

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

double block_standard_error(const std::vector<double>& t, const std::vector<double>& value,
                            double begin, double end, int blocks) {
  std::vector<double> inside;
  for (std::size_t i = 0; i < t.size() && i < value.size(); ++i)
    if (t[i] >= begin && t[i] <= end && std::isfinite(value[i])) inside.push_back(value[i]);
  const std::size_t per_block = inside.size() / static_cast<std::size_t>(blocks);
  if (blocks < 2 || per_block < 2) return 0;
  std::vector<double> means;
  for (int b = 0; b < blocks; ++b) {
    double sum = 0;
    for (std::size_t k = 0; k < per_block; ++k) sum += inside[b * per_block + k];
    means.push_back(sum / static_cast<double>(per_block));
  }
  double mean = 0;
  for (double m : means) mean += m;
  mean /= blocks;
  double squares = 0;
  for (double m : means) squares += (m - mean) * (m - mean);
  return std::sqrt(squares / (blocks - 1) / blocks);
}

namespace {

// The mean of a column over [begin, end] (NaN if no row).
double column_mean(const SeriesTable& series, const std::string& name, double begin, double end) {
  const std::vector<double>& t = series.column("time");
  const std::vector<double>& v = series.column(name);
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= begin && t[i] <= end && std::isfinite(v[i])) {
      sum += v[i];
      ++n;
    }
  return n ? sum / n : std::nan("");
}

}  // namespace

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
  const double w = config.window, tol = config.steady_tolerance;
  if (!run.rest && run.lattice_period > 0) {
    const auto statistics =
        run.judged_by_halves ? halves_window_statistics : periodic_window_statistics;
    m.theta =
        statistics(s.time, s.theta, run.motion_stop, run.lattice_period, run.window_periods, tol);
    m.theta_error =
        block_standard_error(s.time, s.theta, m.theta.begin, m.theta.end, run.window_periods);
  } else if (!run.rest) {
    m.theta = window_statistics(s.time, s.theta, run.motion_stop - w, run.motion_stop, tol);
    m.theta_error = block_standard_error(s.time, s.theta, m.theta.begin, m.theta.end);
  }
  // Under the halves test a window too short for two halves cannot show that it is steady.
  if (!run.rest && config.steady_test == SteadyTest::halves && !run.judged_by_halves)
    m.theta.steady = false;
  if (!run.rest) {
    // The line speed over the second half of the constant-speed part of the motion.
    const double steady_from = run.motion_start + config.ramp;
    const WindowStatistics height = window_statistics(
        s.time, s.contact_y, 0.5 * (steady_from + run.motion_stop), run.motion_stop, tol);
    m.line_speed = height.slope;
  }
  m.theta_end = window_statistics(s.time, s.theta, run.end - w, run.end, tol);
  m.theta_end_error = block_standard_error(s.time, s.theta, m.theta_end.begin, m.theta_end.end);
  m.slip_length = std::nan("");
  if (!config.slip_probe.empty() && !run.rest) {
    try {
      m.u_wall = column_mean(series, "u_wall_" + config.slip_probe, m.theta.begin, m.theta.end);
      m.u_centre = column_mean(series, "u_centre_" + config.slip_probe, m.theta.begin, m.theta.end);
      const double excess = m.u_centre - m.u_wall;
      m.slip_length = excess * (m.u_centre >= 0 ? 1 : -1) > 0
                          ? run.slip_half_width * m.u_wall / (2 * excess)
                          : std::numeric_limits<double>::infinity();
    } catch (const SeriesError& e) {
      m.note = e.what();
      return m;
    }
  }
  const bool moving_ok = run.rest || m.theta.samples >= 3;
  if (!moving_ok || m.theta_end.samples == 0) {
    m.note = series.file() + ": too few rows with a measured angle in the windows (moving " +
             std::to_string(m.theta.samples) + ", end " + std::to_string(m.theta_end.samples) +
             "): lower output.series_interval or lengthen study.window";
    return m;
  }
  m.measured = true;
  return m;
}

double mean_probe_angle(const SeriesTable& series, const std::vector<std::string>& probes,
                        double begin, double end) {
  const ProbeSeries s = probe_series(series, probes);
  return window_statistics(s.time, s.theta, begin, end, 0).mean;  // NaN without a row
}

RelaxedAngle analyse_relaxation(const SeriesTable& series, const StudyConfig& config) {
  const ProbeSeries s = probe_series(series, config.probes);
  RelaxedAngle r;
  r.theta = window_statistics(s.time, s.theta, config.relax - config.window, config.relax,
                              config.steady_tolerance);
  r.error = block_standard_error(s.time, s.theta, r.theta.begin, r.theta.end);
  return r;
}

}  // namespace capsph
