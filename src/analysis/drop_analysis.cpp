#include "analysis/drop_analysis.hpp"

#include "analysis/interface_particles.hpp"
#include "neighbours/pair_loop.hpp"
#include "output/profiling_region.hpp"
#include "scene/pair_force_shape.hpp"
#include "smoothing/smoothing_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace capsph {

namespace {

constexpr Real pi = 3.14159265358979323846;

bool is_fluid(const ParticleState<Kokkos::HostSpace>& s, std::size_t i) {
  return s.kind(i) == static_cast<int>(ParticleKind::fluid);
}

// Sum over the fluid neighbours j of r_ij . f_ij, the forces on i that hold a drop at rest: the
// symmetric SPH pressure force -m_i m_j (P_i/rho_i^2 + P_j/rho_j^2) grad_i W_ij and the pair
// force s_ab F(r) e_ij. Viscous forces vanish at rest and are left out.
template <class Kernel, class Shape>
struct PairVirial {
  Kernel kernel;
  Shape shape;
  bool pair;
  const std::vector<Real>& strength;
  int num_materials;
  const ParticleState<Kokkos::HostSpace>& s;
  int i;
  Real sum = 0;
  void operator()(const int j, const Real, const Real, const Real r2) {
    if (j == i || !is_fluid(s, static_cast<std::size_t>(j))) return;
    const Real r = std::sqrt(r2);
    const Real pij = s.p(i) / (s.rho(i) * s.rho(i)) + s.p(j) / (s.rho(j) * s.rho(j));
    // grad_i W = r_ij gradient_factor, so r_ij . f_ij = -m_i m_j pij gradient_factor r^2.
    sum -= s.mass(i) * s.mass(j) * pij * kernel.gradient_factor(r) * r2;
    if (pair && r < shape.range() && r > 0)
      sum += strength[static_cast<std::size_t>(s.material(i) * num_materials + s.material(j))] *
             shape.value(r) * r;
  }
};

// Mean total pressure of the core particles: P_i A_i = (1/4) sum_j r_ij . f_ij (half of each
// pair's virial to each particle, 2D pressure = -trace/2 of the stress), A_i = m_i / rho_i.
// pf null: the scene has no pair force (shape is then a placeholder, never evaluated).
template <class Shape>
Real core_virial_pressure(const ParticleState<Kokkos::HostSpace>& s, const Scene& scene,
                          const std::vector<char>& core, const PairForce* pf, const Shape& shape) {
  const bool pair = pf != nullptr;
  static const std::vector<Real> no_strength;
  const std::vector<Real>& strength = pair ? pf->strength : no_strength;
  const Real h = scene.smoothing_length();
  const Real support = smoothing_support_factor(scene.kernel) * h;
  const Real cutoff = pair ? std::max(support, pf->range) : support;
  // The cell list wraps periodic positions in place: work on a copy.
  ParticleState<Kokkos::HostSpace> copy;
  deep_copy_state(copy, s);
  CellList<Kokkos::DefaultHostExecutionSpace> cells;
  cells.build(make_cell_grid(scene.domain, cutoff, scene.periodic_x, scene.periodic_y), copy);
  const auto view = cells.view();
  const int num_materials = static_cast<int>(scene.materials.size());
  return with_smoothing_kernel(scene.kernel, h, [&](auto kernel) {
    Real virial = 0, area = 0;
    for (std::size_t i = 0; i < copy.size(); ++i) {
      if (!core[i]) continue;
      PairVirial<decltype(kernel), Shape> acc{
          kernel, shape, pair, strength, num_materials, copy, static_cast<int>(i)};
      for_each_neighbour(view, copy.x, copy.y, copy.x(i), copy.y(i), cutoff * cutoff, acc);
      virial += 0.25 * acc.sum;
      area += copy.mass(i) / copy.rho(i);
    }
    return area > 0 ? virial / area : Real(0);
  });
}

Real virial_pressure(const ParticleState<Kokkos::HostSpace>& s, const Scene& scene,
                     const std::vector<char>& core) {
  const PairForce* pf = pair_force_of(scene);
  if (!pf) return core_virial_pressure(s, scene, core, pf, CosinePairForce(1));
  return with_pair_force_shape(
      *pf, [&](const auto& shape) { return core_virial_pressure(s, scene, core, pf, shape); });
}

}  // namespace

DropMeasurement measure_drop(const ParticleState<Kokkos::HostSpace>& s, const Scene& scene,
                             const DropOptions& options) {
  impl::ProfilingRegion region("capsph::analysis::measure_drop");
  DropMeasurement m;
  Real mx = 0, my = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!is_fluid(s, i)) continue;
    ++m.particles;
    m.mass += s.mass(i);
    mx += s.mass(i) * s.x(i);
    my += s.mass(i) * s.y(i);
    m.mean_density += s.rho(i);
    m.max_speed = std::max(m.max_speed, std::hypot(s.vx(i), s.vy(i)));
  }
  if (m.particles == 0) throw std::invalid_argument("measure_drop: the state has no fluid");
  m.cx = mx / m.mass;
  m.cy = my / m.mass;
  m.mean_density /= static_cast<Real>(m.particles);

  // Second moments about the centre.
  Real ixx = 0, iyy = 0, ixy = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!is_fluid(s, i)) continue;
    const Real dx = s.x(i) - m.cx, dy = s.y(i) - m.cy;
    ixx += s.mass(i) * dx * dx;
    iyy += s.mass(i) * dy * dy;
    ixy += s.mass(i) * dx * dy;
  }
  m.radius_gyration = std::sqrt((ixx + iyy) / m.mass);
  m.deformation = (ixx - iyy) / (ixx + iyy);
  m.deformation_magnitude = std::sqrt((ixx - iyy) * (ixx - iyy) + 4 * ixy * ixy) / (ixx + iyy);

  // The core, from a first radius at the first fluid material's rest density; then the area
  // radius from the core's mean density.
  Real rho0 = 0;
  for (std::size_t i = 0; i < s.size() && rho0 == 0; ++i)
    if (is_fluid(s, i)) rho0 = scene.materials.at(static_cast<std::size_t>(s.material(i))).density;
  const Real core_radius = options.core_fraction * std::sqrt(m.mass / (pi * rho0));
  std::vector<char> core(s.size(), 0);
  Real core_rho = 0, core_p = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!is_fluid(s, i) || std::hypot(s.x(i) - m.cx, s.y(i) - m.cy) >= core_radius) continue;
    core[i] = 1;
    ++m.core_particles;
    core_rho += s.rho(i);
    core_p += s.p(i);
  }
  if (m.core_particles > 0) {
    m.core_density = core_rho / static_cast<Real>(m.core_particles);
    m.core_pressure = core_p / static_cast<Real>(m.core_particles);
    m.core_virial_pressure = virial_pressure(s, scene, core);
  } else {
    m.core_density = m.mean_density;
  }
  m.radius_area = std::sqrt(m.mass / (pi * m.core_density));

  // Interface particles and the circle through them.
  const Real h = scene.smoothing_length();
  const CellGrid grid = make_cell_grid(scene.domain, smoothing_support_factor(scene.kernel) * h,
                                       scene.periodic_x, scene.periodic_y);
  const std::vector<char> surface =
      find_interface_particles(s, grid, scene.kernel, h, scene.spacing, options.interface_fraction);
  std::vector<Real> sx, sy;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (surface[i]) {
      sx.push_back(s.x(i));
      sy.push_back(s.y(i));
    }
  m.interface_particles = sx.size();
  m.interface_circle = fit_circle(sx, sy);

  // R(theta): the outermost particle in each angle bin.
  const int bins =
      std::max(4, std::min(options.angle_bins, static_cast<int>(m.interface_particles / 3)));
  std::vector<Real> outer(static_cast<std::size_t>(bins), 0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!is_fluid(s, i)) continue;
    const Real dx = s.x(i) - m.cx, dy = s.y(i) - m.cy;
    int b = static_cast<int>((std::atan2(dy, dx) + pi) / (2 * pi) * bins);
    b = std::min(std::max(b, 0), bins - 1);
    outer[static_cast<std::size_t>(b)] =
        std::max(outer[static_cast<std::size_t>(b)], std::hypot(dx, dy));
  }
  m.angle_bins = bins;
  m.radius_min = 1e300;
  for (Real r : outer) {
    if (r <= 0) continue;  // an empty bin (a drop of a few particles)
    m.radius_min = std::min(m.radius_min, r);
    m.radius_max = std::max(m.radius_max, r);
  }
  m.circularity = m.radius_max > 0 ? m.radius_min / m.radius_max : 0;
  Real total = 0;
  for (Real r : outer) total += r;
  for (int n = 0; n < static_cast<int>(m.modes.size()) && total > 0; ++n) {
    Real re = 0, im = 0;
    for (int b = 0; b < bins; ++b) {
      const Real r = outer[static_cast<std::size_t>(b)];
      if (r <= 0) continue;
      const Real theta = -pi + (b + 0.5) * 2 * pi / bins;
      re += r * std::cos(n * theta);
      im += r * std::sin(n * theta);
    }
    m.modes[static_cast<std::size_t>(n)] = std::hypot(re, im) / total;
  }
  return m;
}

DropMeasurement average(const std::vector<DropMeasurement>& samples) {
  DropMeasurement a;
  if (samples.empty()) return a;
  const Real n = static_cast<Real>(samples.size());
  a = samples.front();
  auto mean = [&](auto member) {
    Real sum = 0;
    for (const DropMeasurement& m : samples) sum += m.*member;
    return sum / n;
  };
  a.cx = mean(&DropMeasurement::cx);
  a.cy = mean(&DropMeasurement::cy);
  a.core_density = mean(&DropMeasurement::core_density);
  a.mean_density = mean(&DropMeasurement::mean_density);
  a.radius_area = mean(&DropMeasurement::radius_area);
  a.radius_gyration = mean(&DropMeasurement::radius_gyration);
  a.radius_min = mean(&DropMeasurement::radius_min);
  a.radius_max = mean(&DropMeasurement::radius_max);
  a.circularity = mean(&DropMeasurement::circularity);
  a.core_pressure = mean(&DropMeasurement::core_pressure);
  a.core_virial_pressure = mean(&DropMeasurement::core_virial_pressure);
  a.deformation = mean(&DropMeasurement::deformation);
  a.deformation_magnitude = mean(&DropMeasurement::deformation_magnitude);
  for (std::size_t k = 0; k < a.modes.size(); ++k) {
    Real sum = 0;
    for (const DropMeasurement& m : samples) sum += m.modes[k];
    a.modes[k] = sum / n;
  }
  Real fit = 0, rms = 0;
  for (const DropMeasurement& m : samples) {
    a.max_speed = std::max(a.max_speed, m.max_speed);
    fit += m.interface_circle.radius;
    rms += m.interface_circle.rms_residual;
  }
  a.interface_circle.radius = fit / n;
  a.interface_circle.rms_residual = rms / n;
  return a;
}

LineFit fit_laplace(const std::vector<Real>& radius, const std::vector<Real>& jump) {
  std::vector<Real> curvature;
  for (Real r : radius) curvature.push_back(1 / r);
  return fit_line(curvature, jump);
}

Real period_from_crossings(const std::vector<Real>& time, const std::vector<Real>& signal,
                           Real level) {
  std::vector<Real> crossings;
  const std::size_t n = std::min(time.size(), signal.size());
  for (std::size_t k = 1; k < n; ++k) {
    const Real a = signal[k - 1] - level, b = signal[k] - level;
    if ((a < 0 && b >= 0) || (a > 0 && b <= 0))
      crossings.push_back(time[k - 1] + (time[k] - time[k - 1]) * a / (a - b));
  }
  if (crossings.size() < 2) return 0;
  return 2 * (crossings.back() - crossings.front()) / static_cast<Real>(crossings.size() - 1);
}

namespace {

// Residual of the linear least-squares fit of (1, e cos, e sin) at fixed (w, decay).
Real oscillation_residual(const std::vector<Real>& t, const std::vector<Real>& s, Real w,
                          Real decay, Real coef[3]) {
  Real m[3][3] = {{0}}, rhs[3] = {0};
  const std::size_t n = std::min(t.size(), s.size());
  for (std::size_t k = 0; k < n; ++k) {
    const Real dt = t[k] - t[0], e = std::exp(-decay * dt);
    const Real basis[3] = {1, e * std::cos(w * dt), e * std::sin(w * dt)};
    for (int i = 0; i < 3; ++i) {
      rhs[i] += basis[i] * s[k];
      for (int j = 0; j < 3; ++j) m[i][j] += basis[i] * basis[j];
    }
  }
  // Cramer's rule on the 3x3 normal equations.
  auto det3 = [](const Real a[3][3]) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
           a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  const Real d = det3(m);
  if (!(std::fabs(d) > 0)) return 1e300;
  for (int c = 0; c < 3; ++c) {
    Real mc[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) mc[i][j] = j == c ? rhs[i] : m[i][j];
    coef[c] = det3(mc) / d;
  }
  Real ss = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Real dt = t[k] - t[0], e = std::exp(-decay * dt);
    const Real f = coef[0] + e * (coef[1] * std::cos(w * dt) + coef[2] * std::sin(w * dt));
    ss += (s[k] - f) * (s[k] - f);
  }
  return ss;
}

}  // namespace

DampedOscillation fit_damped_oscillation(const std::vector<Real>& time,
                                         const std::vector<Real>& signal) {
  DampedOscillation fit;
  const std::size_t n = std::min(time.size(), signal.size());
  if (n < 8) return fit;
  Real mean = 0;
  for (std::size_t k = 0; k < n; ++k) mean += signal[k];
  mean /= n;
  const Real guess = period_from_crossings(time, signal, mean);
  if (!(guess > 0)) return fit;
  // Grid over (w, decay), then three refinements around the best point.
  Real w_lo = 2 * pi / (2 * guess), w_hi = 2 * pi / (0.5 * guess);
  Real g_lo = 0, g_hi = 4 * 2 * pi / guess;
  Real best = 1e300, best_w = 0, best_g = 0, coef[3] = {0, 0, 0};
  for (int pass = 0; pass < 4; ++pass) {
    const int steps = 60;
    for (int i = 0; i <= steps; ++i)
      for (int j = 0; j <= steps; ++j) {
        const Real w = w_lo + (w_hi - w_lo) * i / steps;
        const Real g = g_lo + (g_hi - g_lo) * j / steps;
        Real c[3] = {0, 0, 0};
        const Real r = oscillation_residual(time, signal, w, g, c);
        if (r < best) {
          best = r;
          best_w = w;
          best_g = g;
          for (int k = 0; k < 3; ++k) coef[k] = c[k];
        }
      }
    const Real dw = 2 * (w_hi - w_lo) / steps, dg = 2 * (g_hi - g_lo) / steps;
    w_lo = best_w - dw;
    w_hi = best_w + dw;
    g_lo = std::max(Real(0), best_g - dg);
    g_hi = best_g + dg;
  }
  fit.period = 2 * pi / best_w;
  fit.decay_rate = best_g;
  fit.offset = coef[0];
  fit.amplitude = std::hypot(coef[1], coef[2]);
  fit.rms_residual = std::sqrt(best / n);
  fit.valid = true;
  return fit;
}

}  // namespace capsph
