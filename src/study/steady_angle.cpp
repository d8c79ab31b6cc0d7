#include "study/steady_angle.hpp"

#include "study/least_squares_line.hpp"

#include <algorithm>
#include <cmath>

namespace capsph {

WindowStatistics window_statistics(const std::vector<double>& t, const std::vector<double>& value,
                                   double begin, double end, double tolerance) {
  WindowStatistics w;
  w.begin = begin;
  w.end = end;
  std::vector<double> ts, vs;
  for (std::size_t i = 0; i < t.size() && i < value.size(); ++i)
    if (t[i] >= begin && t[i] <= end && std::isfinite(value[i])) {
      ts.push_back(t[i]);
      vs.push_back(value[i]);
    }
  w.samples = ts.size();
  if (ts.empty()) {
    w.mean = w.std_dev = w.slope = w.trend_change = std::nan("");
    return w;
  }
  double sum = 0;
  for (double v : vs) sum += v;
  w.mean = sum / static_cast<double>(vs.size());
  double squares = 0;
  for (double v : vs) squares += (v - w.mean) * (v - w.mean);
  w.std_dev = vs.size() > 1 ? std::sqrt(squares / static_cast<double>(vs.size() - 1)) : 0;
  const LeastSquaresLine line = fit_least_squares_line(ts, vs);
  w.slope = line.valid ? line.slope : 0;
  w.trend_change = w.slope * (end - begin);
  w.steady = w.samples >= 3 && std::fabs(w.trend_change) < tolerance;
  return w;
}

WindowStatistics periodic_window_statistics(const std::vector<double>& t,
                                            const std::vector<double>& value, double end,
                                            double period, int periods, double tolerance) {
  const double begin = end - periods * period;
  WindowStatistics w = window_statistics(t, value, begin, end, tolerance);
  std::vector<double> sum(static_cast<std::size_t>(periods), 0.0), centre, mean;
  std::vector<int> count(static_cast<std::size_t>(periods), 0);
  for (std::size_t i = 0; i < t.size() && i < value.size(); ++i)
    if (t[i] >= begin && t[i] <= end && std::isfinite(value[i])) {
      // The row at `end` itself belongs to the last period.
      const int k = std::min(periods - 1, static_cast<int>((t[i] - begin) / period));
      sum[static_cast<std::size_t>(k)] += value[i];
      ++count[static_cast<std::size_t>(k)];
    }
  for (int k = 0; k < periods; ++k)
    if (count[static_cast<std::size_t>(k)] > 0) {
      centre.push_back(begin + (k + 0.5) * period);
      mean.push_back(sum[static_cast<std::size_t>(k)] / count[static_cast<std::size_t>(k)]);
    }
  const LeastSquaresLine line = fit_least_squares_line(centre, mean);
  w.slope = line.valid ? line.slope : 0;
  w.trend_change = w.slope * (end - begin);
  w.steady = periods >= 2 && static_cast<int>(mean.size()) == periods && w.samples >= 3 &&
             std::fabs(w.trend_change) < tolerance;
  return w;
}

WindowStatistics halves_window_statistics(const std::vector<double>& t,
                                          const std::vector<double>& value, double end,
                                          double period, int periods, double tolerance) {
  WindowStatistics w = periodic_window_statistics(t, value, end, period, periods, tolerance);
  const double mid = end - (periods / 2) * period;
  double sum[2] = {0, 0};
  int count[2] = {0, 0};
  for (std::size_t i = 0; i < t.size() && i < value.size(); ++i)
    if (t[i] >= w.begin && t[i] <= end && std::isfinite(value[i])) {
      const int half = t[i] < mid ? 0 : 1;
      sum[half] += value[i];
      ++count[half];
    }
  const bool both = count[0] > 0 && count[1] > 0;
  w.trend_change = both ? sum[1] / count[1] - sum[0] / count[0] : std::nan("");
  w.steady = periods >= 2 && periods % 2 == 0 && both && w.samples >= 3 &&
             std::fabs(w.trend_change) < tolerance;
  return w;
}

}  // namespace capsph
