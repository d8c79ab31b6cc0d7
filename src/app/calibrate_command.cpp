#include "app/calibrate_command.hpp"

#include "calibration/calibration_sigma.hpp"
#include "calibration/calibration_theta.hpp"
#include "calibration/scene_calibration.hpp"
#include "core/execution_spaces.hpp"
#include "core/physics_revision.hpp"
#include "core/version.hpp"
#include "output/atomic_file.hpp"
#include "output/run_record.hpp"
#include "scene/scene_description.hpp"

#include <toml.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <algorithm>
#include <sstream>

namespace capsph {

namespace {

// What the result depends on: the resolved scene without provenance, the radii, the code.
std::string inputs_of(const Scene& scene, const std::vector<double>& radii) {
  Scene anonymous = scene;
  anonymous.file.clear();
  anonymous.overrides.clear();
  std::ostringstream o;
  o << describe_scene(anonymous) << "\nradii =";
  for (double r : radii) o << ' ' << toml_float(r);
  o << "\ncode = " << git_description() << "\n";
  return o.str();
}

template <class ExecSpace>
SigmaCalibration run_calibration(const Scene& scene, const std::vector<double>& radii) {
  CalibrationSettings settings;
  settings.radii.assign(radii.begin(), radii.end());
  return calibrate_surface_tension<ExecSpace>(scene, settings);
}

std::string calibration_toml(const SigmaCalibration& c, const std::string& key,
                             const std::string& inputs, const std::string& backend) {
  std::ostringstream o;
  o << "# capsph surface-tension calibration from Laplace drops (docs/capillary.md)\n"
    << "[calibration]\n"
    << "kind = \"surface_tension\"\n"
    << "inputs_fingerprint = \"" << key << "\"\n"
    << "code_version = " << toml_string(version_string()) << "\n"
    << "git_description = " << toml_string(git_description()) << "\n"
    << "physics_revision = " << physics_revision << "\n"
    << "backend = " << toml_string(backend) << "\n"
    << "inputs = " << toml_string(inputs, true) << "\n\n"
    << "[result]\n"
    << "estimated_sigma = " << toml_float(c.estimated_sigma) << "  # N/m, continuum\n"
    << "measured_sigma = " << toml_float(c.measured_sigma) << "  # N/m, Laplace slope\n"
    << "calibration_ratio = " << toml_float(c.ratio) << "  # measured / estimated\n"
    << "slope_error = " << toml_float(c.virial_fit.slope_error) << "  # N/m\n"
    << "intercept = " << toml_float(c.virial_fit.intercept) << "  # Pa\n"
    << "rms_residual = " << toml_float(c.virial_fit.rms_residual) << "  # Pa\n";
  for (const LaplaceDrop& d : c.drops)
    o << "\n[[drop]]\n"
      << "radius = " << toml_float(d.radius) << "  # m, as laid out\n"
      << "radius_area = " << toml_float(d.measured.radius_area) << "  # m\n"
      << "pressure_jump = " << toml_float(d.measured.core_virial_pressure) << "  # Pa\n"
      << "samples = " << d.samples << "\n"
      << "steps = " << d.steps << "\n";
  return o.str();
}

// ---- Contact angle (calibration/calibration_theta.hpp) ----

// A sessile scene: no fluid disc to make Laplace drops of, but a solid to wet.
bool is_sessile_scene(const Scene& scene) {
  bool disc = false, solid = !scene.walls.empty();
  for (const Block& b : scene.blocks) {
    disc = disc || (b.shape == BlockShape::disc && b.kind == ParticleKind::fluid);
    solid = solid || b.kind == ParticleKind::solid;
  }
  return !disc && solid;
}

std::string theta_inputs_of(const Scene& scene, const ThetaCalibrationSettings& s) {
  Scene anonymous = scene;
  anonymous.file.clear();
  anonymous.overrides.clear();
  std::ostringstream o;
  o << describe_scene(anonymous) << "\nratios =";
  for (double r : s.ratios) o << ' ' << toml_float(r);
  o << "\nadvancing = " << s.advancing << "\nreceding = " << s.receding
    << "\nbranch = " << branch_name(s.branch)
    << "\nsample_interval = " << toml_float(s.sample_interval)
    << "\nsteady_window = " << toml_float(s.steady_window)
    << "\nsteady_tolerance = " << toml_float(s.steady_tolerance)
    << "\nmax_time = " << toml_float(s.max_time) << "\ncode = " << git_description() << "\n";
  return o.str();
}

void print_theta(const ThetaCalibration& c, std::ostream& out) {
  char line[200];
  const bool adv = c.has(ThetaBranch::advancing), rec = c.has(ThetaBranch::receding);
  out << "  s_ls/s_ll  s_ls (N/m)   Young-Dupre";
  if (adv) out << "  adv (fit)  adv (cap)";
  if (rec) out << "  rec (fit)  rec (cap)";
  out << "\n";
  for (std::size_t k = 0; k < c.ratios.size(); ++k) {
    const double young =
        std::acos(std::fmax(-1.0, std::fmin(1.0, 2 * c.ratios[k] - 1))) * 180 / M_PI;
    std::snprintf(line, sizeof line, "  %-9.4g  %-11.4e  %-11.1f", c.ratios[k],
                  c.ratios[k] * c.liquid_strength, young);
    out << line;
    if (adv) {
      std::snprintf(line, sizeof line, "  %-9.2f  %-9.2f", c.advancing[k], c.advancing_cap[k]);
      out << line;
    }
    if (rec) {
      std::snprintf(line, sizeof line, "  %-9.2f  %-9.2f", c.receding[k], c.receding_cap[k]);
      out << line;
    }
    out << "\n";
  }
  for (const ThetaFit* f : {&c.fit, &c.other}) {
    if (f->ratios.empty()) continue;
    std::snprintf(line, sizeof line,
                  "  fit (%s): cos theta = %.4f + %.4f s_ls/s_ll, rms residual %.3g in cos theta, "
                  "max %.2f degrees\n",
                  branch_name(f->branch), f->intercept, f->slope, f->rms_residual,
                  f->max_residual_degrees);
    out << line;
  }
  for (ThetaBranch b : {ThetaBranch::advancing, ThetaBranch::receding}) {
    if (!c.has(b)) continue;
    out << "  recommended s_ls (" << branch_name(b) << ", piecewise linear in cos theta):";
    for (double target : {45.0, 65.0, 120.0}) {
      try {
        const double r = ratio_for_contact_angle(c, target, b);
        std::snprintf(line, sizeof line, "  %g deg: %.4g s_ll = %.4e N/m;", target, r,
                      r * c.liquid_strength);
      } catch (const std::invalid_argument&) {
        std::snprintf(line, sizeof line, "  %g deg: outside the calibrated range;", target);
      }
      out << line;
    }
    out << "\n";
  }
}

// Angles that fall as the ratio grows (within 0.5 degrees of scatter): the relation inverts.
bool monotone(const ThetaCalibration& c) {
  const std::vector<Real>& d = c.branch == ThetaBranch::advancing ? c.advancing : c.receding;
  for (std::size_t k = 1; k < d.size(); ++k)
    if (d[k] > d[k - 1] + 0.5) return false;
  return true;
}

template <class ExecSpace>
ThetaCalibration run_theta(const Scene& scene, const ThetaCalibrationSettings& settings) {
  return calibrate_contact_angle<ExecSpace>(scene, settings);
}

int calibrate_contact_angle_command(const CalibrateArguments& args, const Scene& scene,
                                    std::ostream& out) {
  ThetaCalibrationSettings settings;
  settings.ratios.assign(args.ratios.begin(), args.ratios.end());
  if (settings.ratios.empty()) settings.ratios = {0.25, 0.5, 0.8, 0.95};
  std::sort(settings.ratios.begin(), settings.ratios.end());
  const std::string branch = args.branch.empty() ? "advancing" : args.branch;
  if (branch != "advancing" && branch != "receding" && branch != "both")
    throw std::invalid_argument("calibrate: unknown branch '" + branch +
                                "': expected advancing, receding or both");
  if (branch == "both") {
    settings.advancing = settings.receding = true;
  } else {
    settings.branch = parse_branch(branch);  // throws for anything else
    settings.advancing = settings.branch == ThetaBranch::advancing;
    settings.receding = !settings.advancing;
  }
  const std::string inputs = theta_inputs_of(scene, settings);
  const std::string key = inputs_fingerprint(inputs);
  const std::filesystem::path file =
      args.out.empty() ? std::filesystem::path("output/calibration") / (scene.name + "_theta.toml")
                       : std::filesystem::path(args.out);
  std::error_code ec;
  if (!args.force && std::filesystem::exists(file, ec)) {
    try {
      const ThetaCalibration cached = read_theta_calibration(file.string());
      if (cached.inputs_fingerprint == key) {
        out << "capsph calibrate: " << file.string() << " matches the inputs (" << key
            << "); reusing it (--force recomputes)\n";
        print_theta(cached, out);
        return monotone(cached) ? 0 : 1;
      }
    } catch (const std::exception&) {
      // An unreadable, damaged or foreign file is recomputed and replaced.
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  const ThetaCalibration c = with_execution_space(args.backend, [&](auto space) {
    return run_theta<typename decltype(space)::type>(scene, settings);
  });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::filesystem::create_directories(file.parent_path().empty() ? "." : file.parent_path());
  write_text_atomically(file, theta_calibration_toml(c, inputs, backend_name(args.backend)));

  char line[240];
  out << "capsph calibrate: " << scene.name << " contact angle (" << c.runs.size()
      << " sessile runs, branch " << branch << ")\n";
  bool steady = true;
  for (const SessileRun& r : c.runs) {
    std::snprintf(line, sizeof line,
                  "  %-9s s_ls/s_ll %-6.4g: left %6.2f right %6.2f (std %.2f/%.2f) cap %6.2f, "
                  "%.1f ms %s, min gap %.2f L0, nearest solid %.2f L0, %.1f s\n",
                  branch_name(r.start), r.ratio, r.final_angle.left, r.final_angle.right,
                  r.left_std, r.right_std, r.final_angle.cap, 1e3 * r.time,
                  r.steady ? "steady" : "NOT STEADY", r.min_gap / scene.spacing,
                  r.min_solid_distance / scene.spacing, r.wall_seconds);
    out << line;
    steady = steady && r.steady;
  }
  print_theta(c, out);
  std::snprintf(line, sizeof line, "  %.1f s of wall time\n", seconds);
  out << line << "  written: " << file.string() << "\n";
  if (!steady) out << "  WARNING: a run stopped at the maximum time before its angle was steady\n";
  const bool inverts = monotone(c);
  if (!inverts) out << "  WARNING: the angle does not fall as the ratio grows\n";
  return steady && inverts ? 0 : 1;
}

}  // namespace

int calibrate_command(const CalibrateArguments& args, std::ostream& out) {
  const Scene scene = read_calibrated_scene(args.scene, args.overrides);
  if (args.contact_angle || is_sessile_scene(scene))
    return calibrate_contact_angle_command(args, scene, out);
  const std::string inputs = inputs_of(scene, args.radii);
  const std::string key = inputs_fingerprint(inputs);
  const std::filesystem::path file =
      args.out.empty() ? std::filesystem::path("output/calibration") / (scene.name + ".toml")
                       : std::filesystem::path(args.out);

  std::error_code ec;
  if (!args.force && std::filesystem::exists(file, ec)) {
    try {
      const toml::value cached = toml::parse(file.string());
      if (toml::find<std::string>(cached, "calibration", "inputs_fingerprint") == key) {
        out << "capsph calibrate: " << file.string() << " matches the inputs (" << key
            << "); reusing it (--force recomputes)\n"
            << "  calibration_ratio = " << toml::find<double>(cached, "result", "calibration_ratio")
            << "\n";
        return 0;
      }
    } catch (const std::exception&) {
      // An unreadable or foreign file is recomputed and replaced.
    }
  }

  const SigmaCalibration c = with_execution_space(args.backend, [&](auto space) {
    return run_calibration<typename decltype(space)::type>(scene, args.radii);
  });
  std::filesystem::create_directories(file.parent_path().empty() ? "." : file.parent_path());
  write_text_atomically(file, calibration_toml(c, key, inputs, backend_name(args.backend)));

  char line[160];
  out << "capsph calibrate: " << scene.name << " (" << c.drops.size() << " Laplace drops)\n";
  out << "  radius (m)     R_area (m)     jump (Pa)   samples\n";
  Real smallest_jump = 1e300;
  for (const LaplaceDrop& d : c.drops) {
    std::snprintf(line, sizeof line, "  %-13.4e  %-13.4e  %-10.2f  %zu\n", d.radius,
                  d.measured.radius_area, d.measured.core_virial_pressure, d.samples);
    out << line;
    smallest_jump = std::fmin(smallest_jump, std::fabs(d.measured.core_virial_pressure));
  }
  std::snprintf(line, sizeof line,
                "  sigma measured %.5g +- %.2g N/m, continuum %.5g N/m, ratio %.4f\n"
                "  fit intercept %.3g Pa, rms residual %.3g Pa\n",
                c.measured_sigma, c.virial_fit.slope_error, c.estimated_sigma, c.ratio,
                c.virial_fit.intercept, c.virial_fit.rms_residual);
  out << line << "  written: " << file.string() << "\n";
  const bool line_fit = std::fabs(c.virial_fit.intercept) <= 0.05 * smallest_jump &&
                        c.virial_fit.rms_residual <= 0.02 * smallest_jump;
  if (!line_fit) out << "  WARNING: the jumps are not a line through the origin in 1/R\n";
  return line_fit ? 0 : 1;
}

}  // namespace capsph
