#include "analysis/contact_angle.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace capsph {

ContactAngle measure_contact_angle(const LiquidField& liquid, const WallLine& wall,
                                   std::array<Real, 2> liquid_direction,
                                   const ContactLineWindow& window) {
  ContactAngle result;
  const Real wx = liquid_direction[0], wy = liquid_direction[1];
  const Real tx = -wall.ny, ty = wall.nx;  // wall tangent
  const auto& f = liquid.fluid();

  // Contact-line estimate: the fluid particle in the wall band furthest from the liquid.
  std::size_t estimate = f.size();
  Real best = -1e300;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Real d = (f.x(i) - wall.px) * wall.nx + (f.y(i) - wall.py) * wall.ny;
    if (d < window.near || d > window.far) continue;
    const Real along = -(f.x(i) * wx + f.y(i) * wy);
    if (along > best) {
      best = along;
      estimate = i;
    }
  }
  if (estimate == f.size()) return result;
  const Real ex = f.x(estimate), ey = f.y(estimate);
  const Real t_est = (ex - wall.px) * tx + (ey - wall.py) * ty;

  // Marching squares on a grid in the wall frame (t along the wall, d from it).
  const Real step = Real(0.5) * liquid.spacing();
  const Real reach = 2 * window.far + 2 * liquid.smoothing_length();
  const int nt = static_cast<int>(2 * reach / step) + 1, nd = static_cast<int>(reach / step) + 1;
  auto at = [&](int it, int id, Real& px, Real& py) {
    const Real t = t_est - reach + it * step, d = id * step;
    px = wall.px + t * tx + d * wall.nx;
    py = wall.py + t * ty + d * wall.ny;
  };
  // Only the part of the grid whose edges can hold a kept crossing is evaluated: a crossing lies
  // on an edge within one step of its end points, and is kept only within [near, far] of the wall
  // and within 2 far of the estimate (so |t - t_est| <= 2 far). Two steps of margin; the lattice
  // and the order in which crossings are collected are those of the whole grid, so the fit is
  // the same to the bit, at a third of the colour evaluations (docs/performance.md).
  const auto clamp_index = [](Real v, int n) {
    return static_cast<int>(std::fmin(std::fmax(v, Real(0)), Real(n - 1)));
  };
  const int id_lo = clamp_index(std::floor(window.near / step) - 2, nd);
  const int id_hi = clamp_index(std::ceil(window.far / step) + 2, nd);
  const int it_lo = clamp_index(std::floor((reach - 2 * window.far) / step) - 2, nt);
  const int it_hi = clamp_index(std::ceil((reach + 2 * window.far) / step) + 2, nt);
  std::vector<Real> level(static_cast<std::size_t>(nt * nd));
  for (int id = id_lo; id <= id_hi; ++id)
    for (int it = it_lo; it <= it_hi; ++it) {
      Real px, py;
      at(it, id, px, py);
      level[static_cast<std::size_t>(id * nt + it)] = liquid.colour(px, py) - Real(0.5);
    }
  std::vector<Real> fx, fy;
  auto crossing = [&](int i0, int j0, int i1, int j1) {
    const Real a = level[static_cast<std::size_t>(j0 * nt + i0)];
    const Real b = level[static_cast<std::size_t>(j1 * nt + i1)];
    if ((a < 0) == (b < 0)) return;
    Real x0, y0, x1, y1;
    at(i0, j0, x0, y0);
    at(i1, j1, x1, y1);
    const Real s = a / (a - b);
    const Real px = x0 + s * (x1 - x0), py = y0 + s * (y1 - y0);
    const Real d = (px - wall.px) * wall.nx + (py - wall.py) * wall.ny;
    if (d < window.near || d > window.far) return;
    if (std::hypot(px - ex, py - ey) > 2 * window.far) return;
    fx.push_back(px);
    fy.push_back(py);
  };
  for (int id = id_lo; id <= id_hi; ++id)
    for (int it = it_lo; it <= it_hi; ++it) {
      if (it + 1 <= it_hi) crossing(it, id, it + 1, id);
      if (id + 1 <= id_hi) crossing(it, id, it, id + 1);
    }
  const std::size_t n = fx.size();
  result.points = static_cast<int>(n);
  if (n < 4) return result;

  // Principal axis e1 of the points (largest spread) and its normal e2.
  Real mx = 0, my = 0;
  for (std::size_t k = 0; k < n; ++k) {
    mx += fx[k];
    my += fy[k];
  }
  mx /= n;
  my /= n;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d d(fx[k] - mx, fy[k] - my);
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d e1 = eig.eigenvectors().col(1), e2 = eig.eigenvectors().col(0);

  // v = c0 + c1 u + c2 u^2 in that frame.
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd b(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d d(fx[k] - mx, fy[k] - my);
    const Real u = d.dot(e1);
    a(k, 0) = 1;
    a(k, 1) = u;
    a(k, 2) = u * u;
    b(k) = d.dot(e2);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < 3) return result;
  const Eigen::Vector3d c = qr.solve(b);
  result.rms_residual = std::sqrt((a * c - b).squaredNorm() / n);

  // Intersection with the wall: n.(p(u) - P) = 0, a quadratic A u^2 + B u + C = 0.
  const Eigen::Vector2d normal(wall.nx, wall.ny), mean(mx, my), origin(wall.px, wall.py);
  const Real e1n = e1.dot(normal), e2n = e2.dot(normal);
  const Real qa = c(2) * e2n, qb = e1n + c(1) * e2n, qc = (mean - origin).dot(normal) + c(0) * e2n;
  const Eigen::Vector2d est(ex - mx, ey - my);
  const Real u_est = est.dot(e1);
  Real u = 0;
  if (std::fabs(qa) < 1e-12 * std::fabs(qb)) {
    if (qb == 0) return result;
    u = -qc / qb;
  } else {
    const Real disc = qb * qb - 4 * qa * qc;
    if (disc < 0) return result;  // the fitted interface does not reach the wall
    const Real r1 = (-qb - std::sqrt(disc)) / (2 * qa), r2 = (-qb + std::sqrt(disc)) / (2 * qa);
    u = std::fabs(r1 - u_est) < std::fabs(r2 - u_est) ? r1 : r2;
  }
  const Eigen::Vector2d point = mean + u * e1 + (c(0) + c(1) * u + c(2) * u * u) * e2;
  Eigen::Vector2d tangent = e1 + (c(1) + 2 * c(2) * u) * e2;
  if (tangent.dot(normal) < 0) tangent = -tangent;  // away from the wall
  const Real cosine = tangent.normalized().dot(Eigen::Vector2d(wx, wy));
  result.degrees = std::acos(std::fmax(-1.0, std::fmin(1.0, cosine))) * 180 / M_PI;
  result.contact_x = point(0);
  result.contact_y = point(1);
  result.valid = true;
  return result;
}

}  // namespace capsph
