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
                                const StudyConfig& config) {
  std::vector<StudyFit> fits;
  for (StudyDirection d : config.directions)
    for (bool with : config.interfacial) {
      StudyFit f;
      f.direction = d;
      f.interfacial = with;
      // theta_s: the quasi-static run's angle at rest after moving this way; without one, the
      // mean relaxed angle of the group's runs (the same rest state before any motion).
      double relaxed_sum = 0;
      int relaxed_count = 0;
      f.theta_s = nan_value;
      for (const auto& r : results) {
        if (r.run.direction != d || r.run.interfacial != with || !r.measured.measured) continue;
        if (r.run.quasi_static) {
          f.theta_s = r.measured.theta_rest.mean;
          f.theta_s_source = "quasi_static";
        } else {
          relaxed_sum += r.measured.theta_static;
          ++relaxed_count;
        }
      }
      if (f.theta_s_source.empty()) {
        f.theta_s_source = "relaxed";
        f.theta_s = relaxed_count ? relaxed_sum / relaxed_count : nan_value;
      }
      std::vector<double> x, y;
      for (const auto& r : results) {
        if (r.run.direction != d || r.run.interfacial != with || r.run.quasi_static) continue;
        if (!r.measured.measured || !r.measured.theta.steady) continue;
        x.push_back(r.capillary_number(config));
        y.push_back(std::fabs(std::cos(f.theta_s * degree) -
                              std::cos(r.measured.theta.mean * degree)));
      }
      f.fit = fit_power_law(x, y);
      fits.push_back(f);
    }
  return fits;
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
    << "\nsurface_tension = " << toml_float(c.surface_tension) << "\nrelax = " << toml_float(c.relax)
    << "\nramp = " << toml_float(c.ramp) << "\nspeeds = " << list(c.speeds)
    << "\ntravel = " << toml_float(c.travel) << "\nmax_move_time = " << toml_float(c.max_move_time)
    << "\ndirections = [";
  for (std::size_t i = 0; i < c.directions.size(); ++i)
    o << (i ? ", " : "") << '"' << direction_name(c.directions[i]) << '"';
  o << "]\ninterfacial = [";
  for (std::size_t i = 0; i < c.interfacial.size(); ++i)
    o << (i ? ", " : "") << (c.interfacial[i] ? "true" : "false");
  o << "]\n";
  std::string text = o.str();
  if (c.quasi_static.enabled)
    text += "\n[study.quasi_static]\nspeed = " + toml_float(c.quasi_static.speed) +
            "\ntravel = " + toml_float(c.quasi_static.travel) +
            "\nhold = " + toml_float(c.quasi_static.hold) + "\n";
  text += "\n[study.steady]\nwindow = " + toml_float(c.steady_window) +
          "\ntolerance = " + toml_float(c.steady_tolerance) + "\n";
  return text;
}

std::string study_csv(const std::vector<StudyRunResult>& results, const StudyConfig& config,
                      const RunInfo& info) {
  std::string out = "# capsph study: one row per run (docs/study.md)\n" +
                    run_info_comment_block(info) +
                    "run,direction,interfacial,quasi_static,substrate_speed,line_speed,ca,"
                    "theta_static,theta_d_mean,theta_d_std,theta_d_trend,steady,theta_rest,"
                    "samples,wall_seconds\n";
  for (const auto& r : results) {
    const RunMeasurement& m = r.measured;
    const bool ok = m.measured;
    out += r.run.name + "," + direction_name(r.run.direction) + "," +
           (r.run.interfacial ? "1" : "0") + "," + (r.run.quasi_static ? "1" : "0") + "," +
           number(r.run.speed) + "," + number(ok ? m.line_speed : nan_value) + "," +
           number(r.capillary_number(config)) + "," + number(ok ? m.theta_static : nan_value) +
           "," + number(ok ? m.theta.mean : nan_value) + "," +
           number(ok ? m.theta.std_dev : nan_value) + "," +
           number(ok ? m.theta.trend_change : nan_value) + "," +
           (ok && m.theta.steady ? "1" : "0") + "," +
           number(ok && r.run.quasi_static ? m.theta_rest.mean : nan_value) + "," +
           std::to_string(ok ? m.theta.samples : 0) + "," +
           number(r.completed ? r.wall_seconds : nan_value) + "\n";
  }
  return out;
}

std::string fits_csv(const std::vector<StudyFit>& fits, const RunInfo& info) {
  std::string out = "# capsph study: |cos theta_s - cos theta_d| = A Ca^B (docs/study.md)\n" +
                    run_info_comment_block(info) +
                    "direction,interfacial,theta_s,theta_s_source,A,A_err,B,B_err,r_squared,"
                    "points\n";
  for (const auto& f : fits) {
    const PowerLawFit& p = f.fit;
    auto value = [&](double v) { return number(p.fitted ? v : nan_value); };
    out += std::string(direction_name(f.direction)) + "," + (f.interfacial ? "1" : "0") + "," +
           number(f.theta_s) + "," + f.theta_s_source + "," + value(p.A) + "," + value(p.A_error) +
           "," + value(p.B) + "," + value(p.B_error) + "," + value(p.r_squared) + "," +
           std::to_string(p.points) + "\n";
  }
  return out;
}

std::string study_summary(const std::vector<StudyRunResult>& results,
                          const std::vector<StudyFit>& fits, const StudyConfig& config,
                          const StudyTiming& timing) {
  std::ostringstream o;
  char line[256];
  o << "capsph study " << config.name << ": " << results.size() << " runs of " << config.scene
    << "\n";
  o << "  run                              Ca          theta_s  theta_d (std)    steady  v (m/s)\n";
  for (const auto& r : results) {
    const RunMeasurement& m = r.measured;
    if (!r.completed) {
      std::snprintf(line, sizeof line, "  %-32s FAILED (exit %d), log %s\n", r.run.name.c_str(),
                    r.exit_code, r.log.c_str());
    } else if (!m.measured) {
      std::snprintf(line, sizeof line, "  %-32s not measured\n", r.run.name.c_str());
    } else {
      std::snprintf(line, sizeof line, "  %-32s %-11.3e %-8.2f %-7.2f (%.2f)    %-6s  %.3e\n",
                    r.run.name.c_str(), r.capillary_number(config), m.theta_static,
                    r.run.quasi_static ? m.theta_rest.mean : m.theta.mean,
                    r.run.quasi_static ? m.theta_rest.std_dev : m.theta.std_dev,
                    m.theta.steady ? "yes" : "no", m.line_speed);
    }
    o << line;
  }
  o << "quasi-static and fitted angles: |cos theta_s - cos theta_d| = A Ca^B\n";
  for (const auto& f : fits) {
    const std::string label = std::string(direction_name(f.direction)) +
                              (f.interfacial ? ", with eta*" : ", without eta*");
    std::snprintf(line, sizeof line, "  %-26s theta_s = %.2f deg (%s)", label.c_str(), f.theta_s,
                  f.theta_s_source == "quasi_static" ? "quasi-static" : "relaxed, no quasi-static run");
    o << line;
    if (f.fit.fitted)
      std::snprintf(line, sizeof line, "; A = %.4g +- %.2g, B = %.4f +- %.4f, R^2 = %.4f, %zu points\n",
                    f.fit.A, f.fit.A_error, f.fit.B, f.fit.B_error, f.fit.r_squared, f.fit.points);
    else
      std::snprintf(line, sizeof line, "; %s\n", f.fit.note.c_str());
    o << line;
    // A power law through points that scatter about theta_s says nothing about the rate: flag
    // it, so B = -1.2 +- 0.9 is not read as an exponent.
    if (f.fit.fitted && (std::fabs(f.fit.B) < 2 * f.fit.B_error || f.fit.r_squared < 0.5))
      o << "    no significant dependence on Ca: |B| < 2 standard errors or R^2 < 0.5\n";
  }
  std::snprintf(line, sizeof line,
                "wall time %.1f s; %d runs ran (%d reused), up to %d at once (jobs = %d)\n",
                timing.wall_seconds, timing.ran, timing.reused, timing.max_parallel, timing.jobs);
  o << line;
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
                        const StudyTiming& timing, const RunInfo& info) {
  ensure_directory(out);
  write_text_atomically(out / "study.csv", study_csv(results, config, info));
  write_text_atomically(out / "fits.csv", fits_csv(fits, info));
  write_text_atomically(out / "summary.txt", study_summary(results, fits, config, timing));
}

}  // namespace capsph
