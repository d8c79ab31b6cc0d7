#pragma once
// The contact angle over the last part of a phase: its mean and spread, and whether it has
// stopped changing. "Steady" means the least-squares trend of theta over the window changes it
// by less than a tolerance (degrees) from the window's start to its end: an angle still
// relaxing towards its dynamic value shows a trend, a steady one only scatter.
//
// A contact line moving over the solid lattice sticks and slips with the period L0 / v
// (docs/tube.md): its angle oscillates by about a degree. Over a window of whole periods the mean
// averages every phase alike, and the trend is taken from the means of the single periods, so
// the oscillation itself reads as neither a trend nor a bias.
#include <vector>

namespace capsph {

struct WindowStatistics {
  double begin = 0, end = 0;     // the window [begin, end] (s)
  std::size_t samples = 0;       // rows inside it
  double mean = 0, std_dev = 0;  // of the value (std: sample standard deviation, n - 1)
  double slope = 0;              // least-squares d value / dt
  double trend_change = 0;  // slope * (end - begin): the change the trend makes over the window
                            // (the halves test: the second half's mean minus the first's)
  bool steady = false;      // >= 3 samples and |trend_change| < tolerance
};

// Statistics of value(t) over the rows with begin <= t <= end.
WindowStatistics window_statistics(const std::vector<double>& t, const std::vector<double>& value,
                                   double begin, double end, double tolerance);

// The same over `periods` (>= 2) whole periods ending at `end`: mean and spread of the rows, the
// slope the least-squares line through the period means (each at its period's centre), and
// steady when that trend changes the value by less than `tolerance` over the window.
WindowStatistics periodic_window_statistics(const std::vector<double>& t,
                                            const std::vector<double>& value, double end,
                                            double period, int periods, double tolerance);

// The same window (an even number of periods), judged by its halves (SteadyTest::halves,
// study/study_file.hpp): trend_change is the mean of the second half's rows minus the first's,
// and the window is steady when each half has a row and they differ by less than `tolerance`.
// The slope is still the trend's (the line through the period means).
WindowStatistics halves_window_statistics(const std::vector<double>& t,
                                          const std::vector<double>& value, double end,
                                          double period, int periods, double tolerance);

}  // namespace capsph
