#include "study/study_report.hpp"

#include "output/atomic_file.hpp"
#include "output/run_record.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace capsph {

namespace {

constexpr double degree = 3.14159265358979323846 / 180;

// %.17g: every number reads back bit for bit, like series.csv.
std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

const double nan_value = std::nan("");

}  // namespace

double StudyRunResult::capillary_number(const StudyConfig& c) const {
  return measured.measured ? c.viscosity * std::fabs(measured.line_speed) / c.surface_tension
                           : nan_value;
}

std::vector<StudyFit> fit_study(const std::vector<StudyRunResult>& results,
                                const StudyConfig& config, const RelaxedAngle& relaxed) {
  std::vector<StudyFit> fits;
  for (StudyDirection d : config.directions)
    for (bool with : config.interfacial) {
      StudyFit f;
      f.direction = d;
      f.interfacial = with;
      f.theta_s = relaxed.theta.mean;
      f.theta_s_error = relaxed.error;
      f.theta_s_source = "relaxed";
      const StudyRunResult *qs = nullptr, *rest = nullptr;
      for (const auto& r : results) {
        if (!r.measured.measured) continue;
        if (rest_branch_serves(config, r.run, with)) rest = &r;
        if (r.run.interfacial == with && r.run.quasi_static && r.run.direction == d) qs = &r;
      }
      if (qs) {
        f.theta_s = qs->measured.theta_end.mean;
        double variance = qs->measured.theta_end_error * qs->measured.theta_end_error;
        if (rest) {
          f.creep = rest->measured.theta_end.mean - relaxed.theta.mean;
          f.theta_s -= f.creep;
          variance += rest->measured.theta_end_error * rest->measured.theta_end_error +
                      relaxed.error * relaxed.error;
        }
        f.theta_s_error = std::sqrt(variance);
        f.theta_s_source = "quasi_static";
      }
      const double sign = d == StudyDirection::advancing ? 1 : -1;
      std::vector<double> x, y;
      for (const auto& r : results) {
        if (r.run.direction != d || r.run.interfacial != with || r.run.rest) continue;
        if (!r.measured.measured || !r.measured.theta.steady) continue;
        const double theta_d = r.measured.theta.mean - r.measured.creep;
        const double signed_change =
            sign * (std::cos(f.theta_s * degree) - std::cos(theta_d * degree));
        if (!(signed_change > 0)) {
          f.wrong_side.push_back(r.run.name);
          continue;
        }
        x.push_back(r.capillary_number(config));
        y.push_back(signed_change);
      }
      f.fit = fit_power_law(x, y);
      fits.push_back(f);
    }
  return fits;
}

std::vector<Hysteresis> hysteresis_of(const std::vector<StudyFit>& fits) {
  std::vector<Hysteresis> out;
  for (const StudyFit& a : fits) {
    if (a.direction != StudyDirection::advancing) continue;
    Hysteresis h;
    h.interfacial = a.interfacial;
    for (const StudyFit& r : fits)
      if (r.direction == StudyDirection::receding && r.interfacial == a.interfacial &&
          a.theta_s_source == "quasi_static" && r.theta_s_source == "quasi_static") {
        h.valid = true;
        h.degrees = a.theta_s - r.theta_s;
        h.error = std::hypot(a.theta_s_error, r.theta_s_error);
      }
    out.push_back(h);
  }
  return out;
}

std::vector<Hysteresis> moving_hysteresis_of(const std::vector<StudyRunResult>& results) {
  std::vector<Hysteresis> out;
  for (const StudyRunResult& a : results) {
    if (!a.run.quasi_static || a.run.direction != StudyDirection::advancing || !a.measured.measured)
      continue;
    for (const StudyRunResult& r : results)
      if (r.run.quasi_static && r.run.direction == StudyDirection::receding &&
          r.run.interfacial == a.run.interfacial && r.measured.measured) {
        Hysteresis h;
        h.interfacial = a.run.interfacial;
        h.valid = true;
        h.degrees =
            (a.measured.theta.mean - a.measured.creep) - (r.measured.theta.mean - r.measured.creep);
        h.error = std::hypot(a.measured.theta_error, r.measured.theta_error);
        out.push_back(h);
      }
  }
  return out;
}

std::string describe_study(const StudyConfig& c) {
  std::ostringstream o;
  auto list = [&](const std::vector<double>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + toml_float(v[i]);
    return s + "]";
  };
  o << "[study]\nname = " << toml_string(c.name) << "\nscene = " << toml_string(c.scene)
    << "\njobs = " << c.jobs << "\nthreads = " << c.threads << "\nprobes = [";
  for (std::size_t i = 0; i < c.probes.size(); ++i)
    o << (i ? ", " : "") << toml_string(c.probes[i]);
  o << "]\nmotion = " << c.motion << "\nviscosity = " << toml_float(c.viscosity)
    << "\nsurface_tension = " << toml_float(c.surface_tension)
    << "\nrelax = " << toml_float(c.relax) << "\nramp = " << toml_float(c.ramp)
    << "\nspeeds = " << list(c.speeds) << "\ntravel = " << toml_float(c.travel)
    << "\nspeed_travel = " << toml_float(c.speed_travel) << "\nwindow = " << toml_float(c.window)
    << "\nslip_probe = " << toml_string(c.slip_probe) << "\nset = [";
  for (std::size_t i = 0; i < c.set.size(); ++i) o << (i ? ", " : "") << toml_string(c.set[i]);
  o << "]\ndirections = [";
  for (std::size_t i = 0; i < c.directions.size(); ++i)
    o << (i ? ", " : "") << '"' << direction_name(c.directions[i]) << '"';
  o << "]\ninterfacial = [";
  for (std::size_t i = 0; i < c.interfacial.size(); ++i)
    o << (i ? ", " : "") << (c.interfacial[i] ? "true" : "false");
  o << "]\n";
  std::string text = o.str();
  if (c.quasi_static.enabled)
    text += "\n[study.quasi_static]\nspeed = " + toml_float(c.quasi_static.speed) +
            "\nhold = " + toml_float(c.quasi_static.hold) +
            "\nrest_branches = " + (c.quasi_static.one_rest_branch ? "\"one\"" : "\"each\"") + "\n";
  text += "\n[study.steady]\ntolerance = " + toml_float(c.steady_tolerance) + "\ntest = ";
  text += c.steady_test == SteadyTest::halves
              ? "\"halves\"\nhalf_travel = " + std::to_string(c.steady_half_travel) + "\n"
              : std::string("\"trend\"\n");
  return text;
}

std::string study_csv(const std::vector<StudyRunResult>& results, const StudyConfig& config,
                      const RunInfo& info) {
  std::string out = "# capsph study: one row per run (docs/study.md)\n" +
                    run_info_comment_block(info) +
                    "run,direction,interfacial,quasi_static,rest,substrate_speed,line_speed,ca,"
                    "theta_static,theta_d_mean,theta_d_std,theta_d_err,theta_d_trend,theta_d_creep,"
                    "steady,window_begin,window_end,window_periods,theta_end,theta_end_err,"
                    "u_wall,u_centre,slip_length,samples,wall_seconds\n";
  for (const auto& r : results) {
    const RunMeasurement& m = r.measured;
    const bool ok = m.measured, moving = ok && !r.run.rest;
    auto value = [](bool known, double v) { return number(known ? v : nan_value); };
    out += r.run.name + "," + direction_name(r.run.direction) + "," +
           (r.run.interfacial ? "1" : "0") + "," + (r.run.quasi_static ? "1" : "0") + "," +
           (r.run.rest ? "1" : "0") + "," + number(r.run.speed) + "," +
           value(moving, m.line_speed) + "," + number(r.capillary_number(config)) + "," +
           value(ok, m.theta_static) + "," + value(moving, m.theta.mean) + "," +
           value(moving, m.theta.std_dev) + "," + value(moving, m.theta_error) + "," +
           value(moving, m.theta.trend_change) + "," + value(moving, m.creep) + "," +
           (moving && m.theta.steady ? "1" : "0") + "," + value(moving, m.theta.begin) + "," +
           value(moving, m.theta.end) + "," + std::to_string(moving ? r.run.window_periods : 0) +
           "," + value(ok, m.theta_end.mean) + "," + value(ok, m.theta_end_error) + "," +
           value(moving, m.u_wall) + "," + value(moving, m.u_centre) + "," +
           value(moving, m.slip_length) + "," + std::to_string(ok ? m.theta.samples : 0) + "," +
           number(r.completed ? r.wall_seconds : nan_value) + "\n";
  }
  return out;
}

std::string fits_csv(const std::vector<StudyFit>& fits, const RunInfo& info) {
  std::string out =
      "# capsph study: sign (cos theta_s - cos theta_d) = A Ca^B, sign +1 advancing, -1 "
      "receding (docs/study.md)\n" +
      run_info_comment_block(info) +
      "direction,interfacial,theta_s,theta_s_err,theta_s_source,creep,A,A_err,B,B_err,r_squared,"
      "points,wrong_side\n";
  for (const auto& f : fits) {
    const PowerLawFit& p = f.fit;
    auto value = [&](double v) { return number(p.fitted ? v : nan_value); };
    std::string wrong;
    for (const std::string& w : f.wrong_side) wrong += (wrong.empty() ? "" : " ") + w;
    out += std::string(direction_name(f.direction)) + "," + (f.interfacial ? "1" : "0") + "," +
           number(f.theta_s) + "," + number(f.theta_s_error) + "," + f.theta_s_source + "," +
           number(f.creep) + "," + value(p.A) + "," + value(p.A_error) + "," + value(p.B) + "," +
           value(p.B_error) + "," + value(p.r_squared) + "," + std::to_string(p.points) + "," +
           wrong + "\n";
  }
  return out;
}

std::string study_summary(const std::vector<StudyRunResult>& results,
                          const std::vector<StudyFit>& fits, const StudyConfig& config,
                          const StudyTiming& timing, const std::vector<std::string>& warnings) {
  std::ostringstream o;
  char line[320];
  o << "capsph study " << config.name << ": " << results.size() << " runs of " << config.scene
    << "\n";
  o << "  run                              Ca          theta_d (err)   creep  theta_end (err)  "
       "steady  v (m/s)     slip b (m)\n";
  for (const auto& r : results) {
    const RunMeasurement& m = r.measured;
    if (!r.completed) {
      std::snprintf(line, sizeof line, "  %-32s FAILED (exit %d), log %s\n", r.run.name.c_str(),
                    r.exit_code, r.log.c_str());
    } else if (!m.measured) {
      std::snprintf(line, sizeof line, "  %-32s not measured\n", r.run.name.c_str());
    } else if (r.run.rest) {
      std::snprintf(line, sizeof line, "  %-32s %-11s %-21s %6.2f (%.2f)\n", r.run.name.c_str(),
                    "at rest", "", m.theta_end.mean, m.theta_end_error);
    } else {
      std::snprintf(line, sizeof line,
                    "  %-32s %-11.3e %6.2f (%.2f)  %+5.2f  %6.2f (%.2f)    %-6s  %-11.3e %.3e\n",
                    r.run.name.c_str(), r.capillary_number(config), m.theta.mean, m.theta_error,
                    m.creep, m.theta_end.mean, m.theta_end_error, m.theta.steady ? "yes" : "no",
                    m.line_speed, m.slip_length);
    }
    o << line;
  }
  o << "quasi-static angles and fits: sign (cos theta_s - cos theta_d) = A Ca^B\n";
  for (const auto& f : fits) {
    const std::string label = std::string(direction_name(f.direction)) +
                              (f.interfacial ? ", with eta*" : ", without eta*");
    if (f.theta_s_source == "quasi_static")
      std::snprintf(line, sizeof line,
                    "  %-26s theta_s = %.2f +- %.2f deg (quasi-static, creep "
                    "%+.2f removed)",
                    label.c_str(), f.theta_s, f.theta_s_error, -f.creep);
    else
      std::snprintf(line, sizeof line,
                    "  %-26s theta_s = %.2f +- %.2f deg (relaxed, no "
                    "quasi-static run)",
                    label.c_str(), f.theta_s, f.theta_s_error);
    o << line;
    if (f.fit.fitted)
      std::snprintf(line, sizeof line,
                    "; A = %.4g +- %.2g, B = %.4f +- %.4f, R^2 = %.4f, %zu points\n", f.fit.A,
                    f.fit.A_error, f.fit.B, f.fit.B_error, f.fit.r_squared, f.fit.points);
    else
      std::snprintf(line, sizeof line, "; %s\n", f.fit.note.c_str());
    o << line;
    // A power law through points that scatter about theta_s says nothing about the rate: flag
    // it, so B = -1.2 +- 0.9 is not read as an exponent.
    if (f.fit.fitted && (std::fabs(f.fit.B) < 2 * f.fit.B_error || f.fit.r_squared < 0.5))
      o << "    no significant dependence on Ca: |B| < 2 standard errors or R^2 < 0.5\n";
    if (!f.wrong_side.empty()) {
      o << "    left out, theta_d on the wrong side of theta_s:";
      for (const std::string& w : f.wrong_side) o << " " << w;
      o << "\n";
    }
  }
  for (const Hysteresis& h : hysteresis_of(fits))
    if (h.valid) {
      std::snprintf(line, sizeof line,
                    "hysteresis %s: theta_s advancing - receding = %.2f +- "
                    "%.2f deg\n",
                    h.interfacial ? "with eta*" : "without eta*", h.degrees, h.error);
      o << line;
    }
  for (const Hysteresis& h : moving_hysteresis_of(results)) {
    std::snprintf(line, sizeof line,
                  "hysteresis %s, slow runs in motion (whole lattice periods): "
                  "%.2f +- %.2f deg\n",
                  h.interfacial ? "with eta*" : "without eta*", h.degrees, h.error);
    o << line;
  }
  std::snprintf(line, sizeof line,
                "wall time %.1f s; %d runs ran (%d reused), up to %d at once (jobs = %d)\n",
                timing.wall_seconds, timing.ran, timing.reused, timing.max_parallel, timing.jobs);
  o << line;
  for (const std::string& w : warnings) o << "protocol: " << w << "\n";
  bool header = false;
  for (const auto& r : results)
    if (r.completed && !r.measured.measured) {
      if (!header) o << "not measured:\n";
      header = true;
      o << "  " << r.run.name << ": " << r.measured.note << "\n";
    }
  header = false;
  for (const auto& r : results)
    if (!r.completed) {
      if (!header) o << "failed runs:\n";
      header = true;
      o << "  " << r.run.name << " (exit " << r.exit_code << "): see " << r.log << "\n";
    }
  return o.str();
}

void write_study_report(const std::filesystem::path& out,
                        const std::vector<StudyRunResult>& results,
                        const std::vector<StudyFit>& fits, const StudyConfig& config,
                        const StudyTiming& timing, const RunInfo& info,
                        const std::vector<std::string>& warnings) {
  ensure_directory(out);
  write_text_atomically(out / "study.csv", study_csv(results, config, info));
  write_text_atomically(out / "fits.csv", fits_csv(fits, info));
  write_text_atomically(out / "summary.txt",
                        study_summary(results, fits, config, timing, warnings));
}

}  // namespace capsph
