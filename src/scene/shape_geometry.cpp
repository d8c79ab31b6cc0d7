#include "scene/shape_geometry.hpp"

#include <cmath>
#include <limits>

namespace capsph {

namespace {

Real cross(Real ax, Real ay, Real bx, Real by) { return ax * by - ay * bx; }

// Orientation of c against the line a -> b: > 0 left, < 0 right, 0 on it.
Real orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  return cross(b[0] - a[0], b[1] - a[1], c[0] - a[0], c[1] - a[1]);
}

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::fmin(a[0], b[0]) <= p[0] && p[0] <= std::fmax(a[0], b[0]) &&
         std::fmin(a[1], b[1]) <= p[1] && p[1] <= std::fmax(a[1], b[1]);
}

// Closed segments ab and cd share a point (exact orientation tests; collinear overlaps count).
bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const Real o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const Real o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
         (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

}  // namespace

Real signed_area(const std::vector<Vec2>& v) {
  Real twice = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    twice += cross(a[0], a[1], b[0], b[1]);
  }
  return twice / 2;
}

std::pair<int, int> first_crossing(const std::vector<Vec2>& v) {
  const int n = static_cast<int>(v.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const bool neighbours = j == i + 1 || (i == 0 && j == n - 1);
      const Vec2 &a = v[i], &b = v[(i + 1) % n], &c = v[j], &d = v[(j + 1) % n];
      if (!neighbours) {
        if (segments_meet(a, b, c, d)) return {i, j};
        continue;
      }
      // Neighbours share a vertex; they cross only by folding back onto each other.
      const Vec2& far_i = i + 1 == j ? a : b;  // the vertex of edge i not shared with edge j
      const Vec2& far_j = i + 1 == j ? d : c;
      const Vec2& shared = i + 1 == j ? b : a;
      if (orientation(far_i, shared, far_j) == 0) {
        const Real dot = (far_i[0] - shared[0]) * (far_j[0] - shared[0]) +
                         (far_i[1] - shared[1]) * (far_j[1] - shared[1]);
        if (dot > 0) return {i, j};
      }
    }
  return {-1, -1};
}

bool inside_polygon(const std::vector<Vec2>& v, Real x, Real y, Real tolerance) {
  bool inside = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    const Vec2 &a = v[i], &b = v[j];
    if ((a[1] > y) != (b[1] > y)) {
      const Real x_cross = a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
      if (x < x_cross) inside = !inside;
    }
  }
  if (inside || !(tolerance > 0)) return inside;
  // Ccw or not, the distance to the boundary does not depend on the orientation.
  Real best = std::numeric_limits<Real>::max();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 &a = v[i], &b = v[(i + 1) % v.size()];
    const Real ex = b[0] - a[0], ey = b[1] - a[1];
    const Real t =
        std::fmin(1, std::fmax(0, ((x - a[0]) * ex + (y - a[1]) * ey) / (ex * ex + ey * ey)));
    best = std::fmin(best, std::hypot(a[0] + t * ex - x, a[1] + t * ey - y));
  }
  return best <= tolerance;
}

SurfaceDistance polygon_surface(const std::vector<Vec2>& v, Real x, Real y) {
  SurfaceDistance out;
  out.depth = std::numeric_limits<Real>::max();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 &a = v[i], &b = v[(i + 1) % v.size()];
    const Real ex = b[0] - a[0], ey = b[1] - a[1];
    const Real length = std::hypot(ex, ey);
    const Real t =
        std::fmin(1, std::fmax(0, ((x - a[0]) * ex + (y - a[1]) * ey) / (length * length)));
    const Real px = a[0] + t * ex, py = a[1] + t * ey;
    const Real d = std::hypot(px - x, py - y);
    if (!(d < out.depth)) continue;
    out.depth = d;
    // Counter-clockwise: the interior is on the left of each edge, so (ey, -ex) points out.
    // From an interior point the direction to the nearest point is the outward normal of the
    // surface there (of the edge, or of the rounded offset around a convex vertex).
    if (d > 1e-12 * length) {
      out.nx = (px - x) / d;
      out.ny = (py - y) / d;
    } else {
      out.nx = ey / length;
      out.ny = -ex / length;
    }
  }
  return out;
}

SurfaceDistance circle_surface(const CircleShape& c, Real x, Real y) {
  const Real dx = x - c.center[0], dy = y - c.center[1];
  const Real r = std::hypot(dx, dy);
  SurfaceDistance out;
  out.depth = c.radius - r;
  if (r > 0) {
    out.nx = dx / r;
    out.ny = dy / r;
  }
  return out;
}

}  // namespace capsph
