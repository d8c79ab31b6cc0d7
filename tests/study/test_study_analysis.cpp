// Measuring one run and fitting the study (study/run_analysis.hpp, study/study_report.hpp) on
// synthetic series: theta relaxes at rest to theta_s, then approaches theta_d exponentially while
// the contact line rises at a constant speed; rows where a probe did not measure are ignored.
// A set of runs built from a known law sign (cos theta_s - cos theta_d) = A Ca^B gives A and B
// back; the quasi-static angle is corrected by the rest branch's drift; points on the wrong side
// of theta_s are left out and named; block standard errors and slip lengths have closed forms.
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
  c.window = 0.006;
  c.steady_tolerance = 2.0;
  return c;
}

// theta(t) per probe (left 1 degree above, right 1 below the mean), contact height, and every
// 7th row unmeasured (fit_points 0, garbage values).
SeriesTable synthetic(const StudyRun& run, double theta_s, double theta_d, double tau,
                      double line_speed) {
  std::vector<std::string> names{
      "time",        "theta_left",      "contact_y_left",  "fit_points_left",
      "theta_right", "contact_y_right", "fit_points_right"};
  std::vector<std::vector<double>> cols(names.size());
  for (int i = 0; i * 1e-5 <= run.end + 1e-12; ++i) {
    const double t = i * 1e-5;
    const double moving = t > run.motion_start ? t - run.motion_start : 0;
    const double theta = theta_d + (theta_s - theta_d) * std::exp(-moving / tau);
    const double y = 1e-3 + line_speed * moving;
    const bool bad = i % 7 == 3;
    const std::vector<double> row{
        t, bad ? 0 : theta + 1, bad ? 0 : y, bad ? 0.0 : 20.0, bad ? 180 : theta - 1, bad ? 5 : y,
        20};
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
  const SeriesTable series = synthetic(run, 65, 75, 1e-3, 2e-3);
  const RunMeasurement m = analyse_run(series, run, c);
  ASSERT_TRUE(m.measured) << m.note;
  // The relaxation's last 6 ms, before the motion starts at 10 ms: exactly theta_s.
  const RelaxedAngle relaxed = analyse_relaxation(series, c);
  EXPECT_NEAR(relaxed.theta.mean, 65.0, 1e-12);
  EXPECT_NEAR(relaxed.error, 0.0, 1e-12);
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

// A quasi-static run holding theta_s, then one steady advancing run per Ca whose theta_d follows
// cos theta_d = cos theta_s - A Ca^B exactly, plus creep(k) for the k-th run (its rest drift).
template <class Creep>
std::vector<StudyRunResult> runs_on_the_law(const StudyConfig& c, double A, double B,
                                            double theta_s, const std::vector<double>& cas,
                                            Creep creep) {
  std::vector<StudyRunResult> results;
  StudyRunResult qs;
  qs.run.quasi_static = true;
  qs.measured.measured = true;
  qs.measured.theta_end.mean = theta_s;
  results.push_back(qs);
  for (std::size_t k = 0; k < cas.size(); ++k) {
    StudyRunResult r;
    r.measured.measured = r.measured.theta.steady = true;
    r.measured.line_speed = cas[k] * c.surface_tension / c.viscosity;
    r.measured.creep = creep(k);
    r.measured.theta.mean =
        std::acos(std::cos(theta_s * degree) - A * std::pow(cas[k], B)) / degree + creep(k);
    results.push_back(r);
  }
  return results;
}

TEST(StudyAnalysis, FitRecoversAKnownLawFromRunResults) {
  // Advancing: theta_d > theta_s, cos theta_d = cos theta_s - A Ca^B exactly.
  const StudyConfig c = config();
  const double A = 0.9, B = 0.5, theta_s = 65;
  std::vector<StudyRunResult> results =
      runs_on_the_law(c, A, B, theta_s, {1e-4, 3e-4, 1e-3, 3e-3}, [](std::size_t) { return 0.0; });
  StudyRunResult unsteady = results.back();  // not steady: left out of the fit
  unsteady.measured.theta.steady = false;
  unsteady.measured.theta.mean = 89;
  results.push_back(unsteady);
  RelaxedAngle relaxed;
  relaxed.theta.mean = 60;  // no rest branch: the relaxed angle plays no part
  const std::vector<StudyFit> fits = fit_study(results, c, relaxed);
  ASSERT_EQ(fits.size(), 1u);
  EXPECT_EQ(fits[0].theta_s_source, "quasi_static");
  EXPECT_EQ(fits[0].theta_s, theta_s);
  ASSERT_TRUE(fits[0].fit.fitted);
  EXPECT_EQ(fits[0].fit.points, 4u);
  EXPECT_NEAR(fits[0].fit.A, A, 1e-9);
  EXPECT_NEAR(fits[0].fit.B, B, 1e-10);
}

// The rest branch's drift over a run's own window (RunMeasurement::creep) comes off theta_d
// before the fit, as it comes off theta_s: runs built from the law and then drifted by a
// different creep each give A and B back exactly.
TEST(StudyAnalysis, TheRestDriftIsRemovedFromThetaD) {
  const StudyConfig c = config();
  const double A = 0.5, B = 0.6, theta_s = 64;
  const std::vector<StudyRunResult> results =
      runs_on_the_law(c, A, B, theta_s, {4e-4, 4e-3, 1.3e-2, 4e-2},
                      [](std::size_t k) { return 0.1 + 0.15 * static_cast<double>(k); });
  const std::vector<StudyFit> fits = fit_study(results, c, RelaxedAngle{});
  ASSERT_TRUE(fits[0].fit.fitted);
  EXPECT_EQ(fits[0].fit.points, 4u);
  EXPECT_NEAR(fits[0].fit.A, A, 1e-9);
  EXPECT_NEAR(fits[0].fit.B, B, 1e-10);
}

// theta_s = the hold's angle minus the rest branch's drift; the errors add in quadrature; a
// receding point above theta_s is on the wrong side: left out, named; the hysteresis is the
// advancing minus the receding theta_s.
TEST(StudyAnalysis, CreepIsRemovedAndWrongSidePointsAreLeftOut) {
  StudyConfig c = config();
  c.directions = {StudyDirection::advancing, StudyDirection::receding};
  std::vector<StudyRunResult> results;
  for (StudyDirection d : c.directions) {
    StudyRunResult qs;
    qs.run.direction = d;
    qs.run.quasi_static = true;
    qs.run.name = std::string(direction_name(d)) + "_qs";
    qs.measured.measured = true;
    qs.measured.theta_end.mean = d == StudyDirection::advancing ? 67.0 : 63.0;
    qs.measured.theta_end_error = 0.3;
    results.push_back(qs);
    for (double ca : {1e-3, 3e-3, 1e-2}) {
      StudyRunResult r;
      r.run.direction = d;
      r.run.name = std::string(direction_name(d)) + "_" + std::to_string(ca);
      r.measured.measured = r.measured.theta.steady = true;
      r.measured.line_speed = ca * c.surface_tension / c.viscosity;
      r.measured.theta.mean = d == StudyDirection::advancing ? 70 + 100 * ca : 59 - 100 * ca;
      results.push_back(r);
    }
  }
  results.back().measured.theta.mean = 63.0 + 0.5;  // receding, yet above its theta_s of 62.5
  StudyRunResult rest;
  rest.run.rest = true;
  rest.run.name = "rest_eta";
  rest.measured.measured = true;
  rest.measured.theta_end.mean = 65.5;  // drifted +0.5 from the relaxed 65
  rest.measured.theta_end_error = 0.4;
  results.push_back(rest);
  RelaxedAngle relaxed;
  relaxed.theta.mean = 65.0;
  relaxed.error = 1.2;
  const std::vector<StudyFit> fits = fit_study(results, c, relaxed);
  ASSERT_EQ(fits.size(), 2u);
  EXPECT_DOUBLE_EQ(fits[0].theta_s, 66.5);
  EXPECT_DOUBLE_EQ(fits[1].theta_s, 62.5);
  EXPECT_DOUBLE_EQ(fits[0].creep, 0.5);
  EXPECT_DOUBLE_EQ(fits[0].theta_s_error, 1.3);  // sqrt(0.3^2 + 0.4^2 + 1.2^2)
  EXPECT_TRUE(fits[0].wrong_side.empty());
  EXPECT_EQ(fits[0].fit.points, 3u);
  ASSERT_EQ(fits[1].wrong_side.size(), 1u);
  EXPECT_EQ(fits[1].wrong_side[0], results[7].run.name);
  EXPECT_EQ(fits[1].fit.points, 2u);
  const std::vector<Hysteresis> h = hysteresis_of(fits);
  ASSERT_EQ(h.size(), 1u);
  ASSERT_TRUE(h[0].valid);
  EXPECT_DOUBLE_EQ(h[0].degrees, 4.0);
  EXPECT_DOUBLE_EQ(h[0].error, std::sqrt(2.0) * 1.3);
}

// With rest_branches = "one" the single rest branch (run with eta*) gives its drift to the fits
// of both settings; with one rest branch each, the setting without a branch keeps theta_s as held.
TEST(StudyAnalysis, OneRestBranchServesEverySetting) {
  StudyConfig c = config();
  c.interfacial = {true, false};
  std::vector<StudyRunResult> results;
  for (bool with : c.interfacial) {
    StudyRunResult qs;
    qs.run.interfacial = with;
    qs.run.quasi_static = true;
    qs.run.name = with ? "advancing_eta_qs" : "advancing_noeta_qs";
    qs.measured.measured = true;
    qs.measured.theta_end.mean = 67.0;
    results.push_back(qs);
  }
  StudyRunResult rest;
  rest.run.rest = true;
  rest.run.interfacial = true;
  rest.run.name = "rest_eta";
  rest.measured.measured = true;
  rest.measured.theta_end.mean = 65.5;  // drifted +0.5 from the relaxed 65
  results.push_back(rest);
  RelaxedAngle relaxed;
  relaxed.theta.mean = 65.0;
  c.quasi_static.one_rest_branch = true;
  const std::vector<StudyFit> shared = fit_study(results, c, relaxed);
  ASSERT_EQ(shared.size(), 2u);
  for (const StudyFit& f : shared) {
    EXPECT_DOUBLE_EQ(f.creep, 0.5) << f.interfacial;
    EXPECT_DOUBLE_EQ(f.theta_s, 66.5) << f.interfacial;
  }
  c.quasi_static.one_rest_branch = false;
  const std::vector<StudyFit> each = fit_study(results, c, relaxed);
  ASSERT_EQ(each.size(), 2u);
  EXPECT_DOUBLE_EQ(each[0].theta_s, 66.5);  // with eta*: its own rest branch
  EXPECT_DOUBLE_EQ(each[1].creep, 0.0);     // without: no rest branch of its own
  EXPECT_DOUBLE_EQ(each[1].theta_s, 67.0);
}

// Four blocks of equal means give zero error; blocks of 0, 0, 1, 1 give the standard error of
// their means, sqrt(1/3 / 4).
TEST(StudyAnalysis, BlockStandardError) {
  std::vector<double> t, flat, step;
  for (int i = 0; i < 40; ++i) {
    t.push_back(i);
    flat.push_back(i % 2);
    step.push_back(i < 20 ? 0 : 1);
  }
  EXPECT_NEAR(block_standard_error(t, flat, 0, 39), 0.0, 1e-15);
  EXPECT_NEAR(block_standard_error(t, step, 0, 39), std::sqrt(1.0 / 3 / 4), 1e-15);
  EXPECT_EQ(block_standard_error(t, step, 0, 6), 0.0);  // fewer than 2 rows per block
}

// The slip length from the probe's mean wall and centre velocities: b = a u_w / (2 (u_c - u_w)).
TEST(StudyAnalysis, SlipLengthFromTheProfileColumns) {
  StudyConfig c = config();
  c.slip_probe = "tube";
  StudyRun run;
  run.motion_start = 0.01;
  run.motion_stop = run.end = 0.03;
  run.slip_half_width = 6e-4;
  SeriesTable base = synthetic(run, 65, 75, 1e-3, 2e-3);
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  for (const char* n : {"time", "theta_left", "contact_y_left", "fit_points_left", "theta_right",
                        "contact_y_right", "fit_points_right"}) {
    names.push_back(n);
    cols.push_back(base.column(n));
  }
  names.push_back("u_wall_tube");
  names.push_back("u_centre_tube");
  cols.push_back(std::vector<double>(cols[0].size(), 0.014));
  cols.push_back(std::vector<double>(cols[0].size(), 0.022));
  const RunMeasurement m = analyse_run(SeriesTable("profile.csv", names, cols), run, c);
  ASSERT_TRUE(m.measured) << m.note;
  EXPECT_NEAR(m.slip_length, 6e-4 * 0.014 / (2 * 0.008), 1e-15);
}

}  // namespace
