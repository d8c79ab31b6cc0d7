// Measuring one run and fitting the study (study/run_analysis.hpp, study/study_report.hpp) on
// synthetic series: theta relaxes at rest to theta_s, then approaches theta_d exponentially while
// the contact line rises at a constant speed; rows where a probe did not measure are ignored.
// A set of runs built from a known law |cos theta_s - cos theta_d| = A Ca^B gives A and B back.
#include "study/run_analysis.hpp"
#include "study/study_report.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace capsph;
constexpr double degree = 3.14159265358979323846 / 180;

StudyConfig config() {
  StudyConfig c;
  c.probes = {"left", "right"};
  c.viscosity = 0.1;
  c.surface_tension = 0.073;
  c.relax = 0.01;
  c.speeds = {1e-3};
  c.directions = {StudyDirection::advancing};
  c.interfacial = {true};
  c.steady_window = 0.3;
  c.steady_tolerance = 2.0;
  return c;
}

// theta(t) per probe (left 1 degree above, right 1 below the mean), contact height, and every
// 7th row unmeasured (fit_points 0, garbage values).
SeriesTable synthetic(const StudyRun& run, double theta_s, double theta_d, double tau,
                      double line_speed) {
  std::vector<std::string> names{"time",        "theta_left",      "contact_y_left",
                                 "fit_points_left", "theta_right", "contact_y_right",
                                 "fit_points_right"};
  std::vector<std::vector<double>> cols(names.size());
  for (int i = 0; i * 1e-5 <= run.end + 1e-12; ++i) {
    const double t = i * 1e-5;
    const double moving = t > run.motion_start ? t - run.motion_start : 0;
    const double theta = theta_d + (theta_s - theta_d) * std::exp(-moving / tau);
    const double y = 1e-3 + line_speed * moving;
    const bool bad = i % 7 == 3;
    const std::vector<double> row{t, bad ? 0 : theta + 1, bad ? 0 : y, bad ? 0.0 : 20.0,
                                  bad ? 180 : theta - 1, bad ? 5 : y, 20};
    for (std::size_t k = 0; k < row.size(); ++k) cols[k].push_back(row[k]);
  }
  return SeriesTable("synthetic.csv", names, cols);
}

TEST(StudyAnalysis, StaticDynamicAngleAndLineSpeed) {
  const StudyConfig c = config();
  StudyRun run;
  run.motion_start = 0.01;
  run.motion_stop = 0.03;
  run.end = 0.03;
  const RunMeasurement m = analyse_run(synthetic(run, 65, 75, 1e-3, 2e-3), run, c);
  ASSERT_TRUE(m.measured) << m.note;
  EXPECT_NEAR(m.theta_static, 65.0, 1e-12);
  // The window [0.024, 0.03] starts 14 tau into the motion: 10 e^-14 = 8e-6 degrees left.
  EXPECT_NEAR(m.theta.mean, 75.0, 1e-5);
  EXPECT_TRUE(m.theta.steady);
  EXPECT_NEAR(m.line_speed, 2e-3, 1e-12);
  // A slow approach (tau = 20 ms, 30 degrees) is not steady in the same window, 14 to 20 ms
  // into the motion: it still changes by 30 (e^-0.7 - e^-1) = 3.9 degrees there.
  const RunMeasurement slow = analyse_run(synthetic(run, 65, 95, 2e-2, 2e-3), run, c);
  EXPECT_FALSE(slow.theta.steady);
}

TEST(StudyAnalysis, MissingProbeColumnIsNotMeasured) {
  StudyConfig c = config();
  c.probes = {"left", "top"};
  StudyRun run;
  run.motion_start = 0.01;
  run.motion_stop = run.end = 0.03;
  const RunMeasurement m = analyse_run(synthetic(run, 65, 75, 1e-3, 2e-3), run, c);
  EXPECT_FALSE(m.measured);
  EXPECT_NE(m.note.find("no column 'theta_top'"), std::string::npos) << m.note;
}

TEST(StudyAnalysis, FitRecoversAKnownLawFromRunResults) {
  // Advancing: theta_d > theta_s, cos theta_d = cos theta_s - A Ca^B exactly.
  const StudyConfig c = config();
  const double A = 0.9, B = 0.5, theta_s = 65;
  std::vector<StudyRunResult> results;
  StudyRunResult qs;
  qs.run.quasi_static = true;
  qs.measured.measured = true;
  qs.measured.theta_rest.mean = theta_s;
  results.push_back(qs);
  for (double ca : {1e-4, 3e-4, 1e-3, 3e-3}) {
    StudyRunResult r;
    r.measured.measured = true;
    r.measured.theta.steady = true;
    r.measured.line_speed = ca * c.surface_tension / c.viscosity;
    r.measured.theta.mean = std::acos(std::cos(theta_s * degree) - A * std::pow(ca, B)) / degree;
    results.push_back(r);
  }
  StudyRunResult unsteady = results.back();  // not steady: left out of the fit
  unsteady.measured.theta.steady = false;
  unsteady.measured.theta.mean = 89;
  results.push_back(unsteady);
  const std::vector<StudyFit> fits = fit_study(results, c);
  ASSERT_EQ(fits.size(), 1u);
  EXPECT_EQ(fits[0].theta_s_source, "quasi_static");
  ASSERT_TRUE(fits[0].fit.fitted);
  EXPECT_EQ(fits[0].fit.points, 4u);
  EXPECT_NEAR(fits[0].fit.A, A, 1e-9);
  EXPECT_NEAR(fits[0].fit.B, B, 1e-10);
}

}  // namespace
