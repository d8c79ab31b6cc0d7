#include "scene/shape_layout.hpp"

#include "scene/shape_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace capsph {

namespace {

constexpr Real pi = 3.14159265358979323846;
// Sites on a shape's boundary are inside it (to this fraction of L0), as for discs and
// rectangles (particle_builder.cpp).
constexpr Real boundary_tolerance = 1e-6;

LatticeSite site(int source, Real x, Real y, Real area, const SurfaceDistance& s) {
  return LatticeSite{x, y, source, area, s.nx, s.ny, s.depth};  // part: none
}

// ---- Circles ------------------------------------------------------------------------------

// Circles binned on a grid of the largest diameter, to find those that may hold a point.
class CircleBins {
 public:
  explicit CircleBins(const std::vector<CircleShape>& circles) {
    for (const CircleShape& c : circles) cell_ = std::max(cell_, 2 * c.radius);
    for (std::size_t i = 0; i < circles.size(); ++i)
      bins_[key(cell_of(circles[i].center[0]), cell_of(circles[i].center[1]))].push_back(i);
  }
  // Calls f(i) for every circle whose centre is within one cell of (x, y).
  template <class F>
  void near(Real x, Real y, F&& f) const {
    const long long cx = cell_of(x), cy = cell_of(y);
    for (long long dy = -1; dy <= 1; ++dy)
      for (long long dx = -1; dx <= 1; ++dx) {
        const auto it = bins_.find(key(cx + dx, cy + dy));
        if (it == bins_.end()) continue;
        for (const std::size_t i : it->second) f(i);
      }
  }

 private:
  long long cell_of(Real v) const { return static_cast<long long>(std::floor(v / cell_)); }
  // Unsigned: a negative cell index shifted as a signed value is undefined behaviour.
  static std::uint64_t key(long long a, long long b) {
    return (static_cast<std::uint64_t>(a) << 32) ^ (static_cast<std::uint64_t>(b) & 0xffffffffULL);
  }
  Real cell_ = 0;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> bins_;
};

// The circles that shape the union (their indices): those not inside an earlier-listed or
// larger one. A circle inside another has its centre within the other's radius, so within one
// cell of the bins.
std::vector<std::size_t> union_members(const std::vector<CircleShape>& circles,
                                       const CircleBins& bins, Real L0) {
  std::vector<std::size_t> kept;
  const Real tol = boundary_tolerance * L0;
  for (std::size_t j = 0; j < circles.size(); ++j) {
    const CircleShape& c = circles[j];
    bool contained = false;
    bins.near(c.center[0], c.center[1], [&](std::size_t i) {
      if (i == j || contained) return;
      const CircleShape& o = circles[i];
      const Real gap = std::hypot(c.center[0] - o.center[0], c.center[1] - o.center[1]);
      const bool inside = gap + c.radius <= o.radius + tol;
      // Equal circles: the first one stays.
      const bool equal = std::fabs(c.radius - o.radius) <= tol && gap <= tol;
      contained = inside && (!equal || i < j);
    });
    if (!contained) kept.push_back(j);
  }
  return kept;
}

// The deepest of the circles that contain (x, y): the depth below the union's surface is at
// least this, and equal to it away from where grains meet.
SurfaceDistance union_surface(const std::vector<CircleShape>& circles, const CircleBins& bins,
                              Real x, Real y) {
  SurfaceDistance best;
  best.depth = -1;
  bins.near(x, y, [&](std::size_t i) {
    const SurfaceDistance s = circle_surface(circles[i], x, y);
    if (s.depth > best.depth) best = s;
  });
  return best;
}

// Rings of circle `index`, leaving out the points inside an earlier member of the union.
void lay_out_rings(const std::vector<CircleShape>& circles, const CircleBins& bins,
                   std::size_t index, Real L0, int max_layers, int source,
                   std::vector<LatticeSite>& sites) {
  const CircleShape& c = circles[index];
  auto inside_earlier = [&](Real x, Real y) {
    bool inside = false;
    bins.near(x, y, [&](std::size_t j) {
      if (j < index &&
          std::hypot(x - circles[j].center[0], y - circles[j].center[1]) < circles[j].radius)
        inside = true;
    });
    return inside;
  };
  const int rings = static_cast<int>(std::floor(c.radius / L0 + boundary_tolerance));
  const int laid = max_layers > 0 ? std::min(rings, max_layers) : rings;
  // The core inside the last ring (radius < L0) gets a centre site when it is not too small
  // for one (0.3 L0: a centre site closer to the last ring would crowd it); else its area
  // goes to the last ring.
  const Real core = c.radius - rings * L0;
  const bool hollow = laid < rings;
  const bool centre = !hollow && (rings == 0 || core >= 0.3 * L0);
  for (int k = 0; k < laid; ++k) {
    const Real r = c.radius - (k + Real(0.5)) * L0;
    const int n = std::max(1, static_cast<int>(std::lround(2 * pi * r / L0)));
    Real area = 2 * pi * r * L0 / n;
    if (k == rings - 1 && !hollow && !centre) area += pi * core * core / n;
    for (int j = 0; j < n; ++j) {
      const Real angle = 2 * pi * j / n;
      const Real x = c.center[0] + r * std::cos(angle), y = c.center[1] + r * std::sin(angle);
      if (inside_earlier(x, y)) continue;
      SurfaceDistance s;
      s.depth = (k + Real(0.5)) * L0;
      s.nx = std::cos(angle);
      s.ny = std::sin(angle);
      // Inside a later grain too: it lies deeper under the union's surface.
      const SurfaceDistance deepest = union_surface(circles, bins, x, y);
      if (deepest.depth > s.depth) s = deepest;
      sites.push_back(site(source, x, y, area, s));
    }
  }
  if (centre && !inside_earlier(c.center[0], c.center[1])) {
    // No direction at the centre: no surface data (the no-slip extrapolation treats it like
    // a lattice solid).
    sites.push_back(site(source, c.center[0], c.center[1], pi * core * core, SurfaceDistance{}));
  }
}

void lay_out_circles_lattice(const std::vector<CircleShape>& circles, const CircleBins& bins,
                             bool solid, Real L0, int source, std::vector<LatticeSite>& sites) {
  Real x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const CircleShape& c : circles) {
    x0 = std::min(x0, c.center[0] - c.radius);
    y0 = std::min(y0, c.center[1] - c.radius);
    x1 = std::max(x1, c.center[0] + c.radius);
    y1 = std::max(y1, c.center[1] + c.radius);
  }
  const auto xs = lattice_positions(x0, x1, L0), ys = lattice_positions(y0, y1, L0);
  if (xs.empty() || ys.empty()) return;
  // Each circle visits the sites of its bounding square; a site inside several is kept once.
  std::vector<std::pair<std::size_t, std::size_t>> inside;  // (row, column)
  auto index_of = [L0](const std::vector<Real>& axis, Real v) {
    return static_cast<long>(std::floor((v - axis.front()) / L0));
  };
  for (const CircleShape& c : circles) {
    const Real r2 = c.radius * c.radius * (1 + 1e-9);
    const long i0 = std::max(0L, index_of(xs, c.center[0] - c.radius));
    const long i1 =
        std::min(static_cast<long>(xs.size()) - 1, index_of(xs, c.center[0] + c.radius) + 1);
    const long j0 = std::max(0L, index_of(ys, c.center[1] - c.radius));
    const long j1 =
        std::min(static_cast<long>(ys.size()) - 1, index_of(ys, c.center[1] + c.radius) + 1);
    for (long j = j0; j <= j1; ++j)
      for (long i = i0; i <= i1; ++i) {
        const Real dx = xs[i] - c.center[0], dy = ys[j] - c.center[1];
        if (dx * dx + dy * dy <= r2) inside.emplace_back(j, i);
      }
  }
  std::sort(inside.begin(), inside.end());
  inside.erase(std::unique(inside.begin(), inside.end()), inside.end());
  for (const auto& [j, i] : inside) {
    const SurfaceDistance s =
        solid ? union_surface(circles, bins, xs[i], ys[j]) : SurfaceDistance{};
    sites.push_back(site(source, xs[i], ys[j], 0, s));
  }
}

// ---- Polygons -----------------------------------------------------------------------------

// One piece of a polygon's inward offset at depth d: a straight piece p0 + t u, t in
// [0, length], or an arc around a reflex vertex.
struct OffsetPiece {
  bool arc = false;
  Vec2 p0{0, 0}, u{0, 0};  // straight: start and direction
  Vec2 out{0, 0};          // straight: outward normal of its edge
  Vec2 centre{0, 0};       // arc: the vertex
  Real angle0 = 0, sweep = 0, radius = 0;
  Real length = 0;
};

// Pieces of the offset at depth d, in order around the counter-clockwise polygon.
std::vector<OffsetPiece> offset_pieces(const std::vector<Vec2>& v, Real d, Real L0) {
  const std::size_t m = v.size();
  std::vector<Vec2> u(m);
  std::vector<Real> length(m), turn(m);  // turn[i]: at vertex i, from edge i-1 to edge i
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % m];
    length[i] = std::hypot(b[0] - a[0], b[1] - a[1]);
    u[i] = {(b[0] - a[0]) / length[i], (b[1] - a[1]) / length[i]};
  }
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2& p = u[(i + m - 1) % m];
    const Vec2& q = u[i];
    turn[i] = std::atan2(p[0] * q[1] - p[1] * q[0], p[0] * q[0] + p[1] * q[1]);
  }
  std::vector<OffsetPiece> pieces;
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t next = (i + 1) % m;
    const Vec2 inward{-u[i][1], u[i][0]};
    // A convex corner ends both offsets at their mitre, d tan(turn/2) from the vertex.
    const Real start = turn[i] > 0 ? d * std::tan(turn[i] / 2) : 0;
    const Real end = turn[next] > 0 ? d * std::tan(turn[next] / 2) : 0;
    const Real left = length[i] - start - end;
    if (left >= -boundary_tolerance * L0) {
      OffsetPiece s;
      s.p0 = {v[i][0] + start * u[i][0] + d * inward[0], v[i][1] + start * u[i][1] + d * inward[1]};
      s.u = u[i];
      s.out = {-inward[0], -inward[1]};
      s.length = std::max<Real>(0, left);
      pieces.push_back(s);
    }
    if (turn[next] < 0) {  // reflex: the offset rounds the vertex at radius d
      OffsetPiece a;
      a.arc = true;
      a.centre = v[next];
      a.radius = d;
      a.angle0 = std::atan2(inward[1], inward[0]);
      a.sweep = turn[next];
      a.length = d * std::fabs(turn[next]);
      pieces.push_back(a);
    }
  }
  return pieces;
}

// Drops a candidate closer than L0/2 to an earlier site of the shape: pieces that meet at a
// mitre, and an offset that collapsed onto the medial axis (traversed there and back), give
// the same point twice, and an offset clipped where the polygon narrows leaves stubs. Sites of
// different layers are at least L0 apart (the distance to the boundary is 1-Lipschitz), so
// only sites of one layer are dropped.
class SiteHash {
 public:
  explicit SiteHash(Real L0) : cell_(L0 / 2) {}
  bool insert_if_new(Real x, Real y) {
    const long long cx = static_cast<long long>(std::floor(x / cell_));
    const long long cy = static_cast<long long>(std::floor(y / cell_));
    for (long long dy = -1; dy <= 1; ++dy)
      for (long long dx = -1; dx <= 1; ++dx) {
        const auto it = cells_.find(key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (const Vec2& p : it->second)
          if (std::hypot(p[0] - x, p[1] - y) < cell_ * (1 - 1e-9)) return false;
      }
    cells_[key(cx, cy)].push_back({x, y});
    return true;
  }

 private:
  // Unsigned: a negative cell index shifted as a signed value is undefined behaviour.
  static std::uint64_t key(long long a, long long b) {
    return (static_cast<std::uint64_t>(a) << 32) ^ (static_cast<std::uint64_t>(b) & 0xffffffffULL);
  }
  Real cell_;
  std::unordered_map<std::uint64_t, std::vector<Vec2>> cells_;
};

void lay_out_polygon_conforming(const std::vector<Vec2>& v, Real L0, int max_layers, int source,
                                std::vector<LatticeSite>& sites) {
  SiteHash seen(L0);
  for (int k = 0; max_layers <= 0 || k < max_layers; ++k) {
    const Real d = (k + Real(0.5)) * L0;
    std::size_t placed = 0;
    for (const OffsetPiece& piece : offset_pieces(v, d, L0)) {
      const int n = std::max(1, static_cast<int>(std::lround(piece.length / L0)));
      const Real step = piece.length / n;
      // A piece shorter than L0/2 (a collapsed offset) stands for about one site's area.
      const Real area = (step >= L0 / 2 ? step : L0) * L0;
      for (int j = 0; j < n; ++j) {
        Real x, y;
        SurfaceDistance s;
        s.depth = d;
        if (piece.arc) {
          const Real angle = piece.angle0 + piece.sweep * (j * step / piece.length);
          x = piece.centre[0] + d * std::cos(angle);
          y = piece.centre[1] + d * std::sin(angle);
          s.nx = -std::cos(angle);
          s.ny = -std::sin(angle);
        } else {
          x = piece.p0[0] + j * step * piece.u[0];
          y = piece.p0[1] + j * step * piece.u[1];
          s.nx = piece.out[0];
          s.ny = piece.out[1];
        }
        // Offsets of far-apart edges cross where the polygon narrows: keep the points that are
        // really d under the surface.
        if (!inside_polygon(v, x, y, 0) ||
            polygon_surface(v, x, y).depth < d - boundary_tolerance * L0)
          continue;
        if (!seen.insert_if_new(x, y)) continue;
        sites.push_back(site(source, x, y, area, s));
        ++placed;
      }
    }
    if (placed == 0) break;
  }
}

void lay_out_polygon_lattice(const std::vector<Vec2>& v, bool solid, Real L0, int source,
                             std::vector<LatticeSite>& sites) {
  Real x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Vec2& p : v) {
    x0 = std::min(x0, p[0]);
    y0 = std::min(y0, p[1]);
    x1 = std::max(x1, p[0]);
    y1 = std::max(y1, p[1]);
  }
  for (Real y : lattice_positions(y0, y1, L0))
    for (Real x : lattice_positions(x0, x1, L0))
      if (inside_polygon(v, x, y, boundary_tolerance * L0))
        sites.push_back(
            site(source, x, y, 0, solid ? polygon_surface(v, x, y) : SurfaceDistance{}));
}

}  // namespace

void lay_out_shape(const Block& b, int source, Real L0, std::vector<LatticeSite>& sites) {
  const bool solid = b.kind == ParticleKind::solid;
  const bool conforming = b.fill == BlockFill::conforming;
  if (b.shape == BlockShape::rectangle) {  // conforming: as the polygon of its corners
    const std::vector<Vec2> corners = {b.min, {b.max[0], b.min[1]}, b.max, {b.min[0], b.max[1]}};
    lay_out_polygon_conforming(corners, L0, b.layers, source, sites);
    return;
  }
  if (b.shape == BlockShape::polygon) {
    if (conforming)
      lay_out_polygon_conforming(b.vertices, L0, b.layers, source, sites);
    else
      lay_out_polygon_lattice(b.vertices, solid, L0, source, sites);
    return;
  }
  const bool disc = b.shape == BlockShape::disc;
  const std::vector<CircleShape> all =
      disc ? std::vector<CircleShape>{CircleShape{b.center, b.radius, 0}} : b.circles;
  const std::vector<std::size_t> members = union_members(all, CircleBins(all), L0);
  std::vector<CircleShape> circles;
  for (const std::size_t i : members) circles.push_back(all[i]);
  const CircleBins bins(circles);
  const std::size_t first = sites.size();
  if (!conforming)
    lay_out_circles_lattice(circles, bins, solid, L0, source, sites);
  else
    for (std::size_t i = 0; i < circles.size(); ++i)
      lay_out_rings(circles, bins, i, L0, b.layers, source, sites);
  if (disc) return;
  // Which circle each site came from, for messages (the deepest one holding a lattice site).
  for (std::size_t k = first; k < sites.size(); ++k) {
    Real deepest = -1e300;
    bins.near(sites[k].x, sites[k].y, [&](std::size_t i) {
      const Real depth = circle_surface(circles[i], sites[k].x, sites[k].y).depth;
      if (depth > deepest) {
        deepest = depth;
        sites[k].part = static_cast<int>(members[i]);
      }
    });
  }
}

}  // namespace capsph
