// Reading series.csv back (study/series_table.hpp): the file the solver's TimeSeriesWriter writes
// reads back bit for bit (nan, inf and -0 included), and malformed files are rejected naming
// the file and the line.
#include "output/time_series_writer.hpp"
#include "study/series_table.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace {

using capsph::parse_series;
using capsph::read_series;
using capsph::SeriesError;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const SeriesError& e) {
    return e.what();
  }
  return "no error";
}

TEST(StudySeriesTable, WriterOutputReadsBackBitForBit) {
  capsph::testing::TempDir dir;
  capsph::RunInfo info;
  info.scene_name = "tube";
  info.scene_text = "[scene]\nname = \"tube\"\n# a comment, with commas\n";
  const std::vector<std::string> columns{"time", "theta_left", "fit_points_left"};
  const std::vector<std::vector<double>> rows{
      {0.0, 65.123456789012345, 12},
      {1.0 / 3.0, std::nan(""), 0},
      {2e-310, std::numeric_limits<double>::infinity(), -0.0},
  };
  {
    capsph::TimeSeriesWriter writer(dir.path(), info, columns);
    for (const auto& r : rows) writer.add_row(r);
  }
  const capsph::SeriesTable t = read_series((dir.path() / "series.csv").string());
  ASSERT_EQ(t.names(), columns);
  ASSERT_EQ(t.rows(), rows.size());
  for (std::size_t c = 0; c < columns.size(); ++c)
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const double v = t.column(columns[c])[r];
      if (std::isnan(rows[r][c]))
        EXPECT_TRUE(std::isnan(v));
      else
        EXPECT_TRUE(same_bits(v, rows[r][c])) << columns[c] << " row " << r;
    }
}

TEST(StudySeriesTable, ErrorsNameFileAndLine) {
  const std::string header = "# title\n# key: value\ntime,theta_left\n";
  EXPECT_EQ(error_of([&] { parse_series(header + "0,1\n0.5\n", "run/series.csv"); }),
            "run/series.csv:5: expected 2 comma-separated values, got 1");
  EXPECT_EQ(error_of([&] { parse_series(header + "0,abc\n", "run/series.csv"); }),
            "run/series.csv:4: column 'theta_left': expected a number, got 'abc'");
  EXPECT_EQ(error_of([&] { parse_series(header + "0,\n", "s.csv"); }),
            "s.csv:4: column 'theta_left': expected a number, got ''");
  EXPECT_EQ(error_of([] { parse_series("# only\n# comments\n", "s.csv"); }),
            "s.csv:2: no header line (every line is a comment or empty)");
  EXPECT_EQ(error_of([] { read_series("/nonexistent/series.csv"); }),
            "/nonexistent/series.csv: cannot open the time series");
  const capsph::SeriesTable t = parse_series(header + "0,1\n", "s.csv");
  EXPECT_EQ(error_of([&] { t.column("theta_right"); }),
            "s.csv: no column 'theta_right' (columns: time, theta_left)");
}

}  // namespace
