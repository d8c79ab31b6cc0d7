#include "scene/particle_builder.hpp"

#include "scene/scene_reader.hpp"
#include "scene/scene_toml.hpp"
#include "scene/around_solids.hpp"
#include "scene/shape_layout.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>

namespace capsph {

namespace {

// Relative tolerances of the lattice rules, in units of L0.
constexpr Real count_tolerance = 1e-6;   // W/L0 = 39.9999999 still gives 40 sites
constexpr Real inside_tolerance = 1e-6;  // sites on the domain boundary are inside

std::string point(Real x, Real y) {
  return "(" + detail::format_short(x) + ", " + detail::format_short(y) + ")";
}

void lay_out_block(const Block& b, int source, Real L0, std::vector<LatticeSite>& sites) {
  if (b.shape != BlockShape::rectangle || b.fill == BlockFill::conforming) {
    lay_out_shape(b, source, L0, sites);
    return;
  }
  const auto xs = lattice_positions(b.min[0], b.max[0], L0);
  const auto ys = lattice_positions(b.min[1], b.max[1], L0);
  for (Real y : ys)
    for (Real x : xs) sites.push_back({x, y, source});
}

// The lattice of one axis of a wall: outer layers (flagged) around the inner lattice.
void wall_axis(Real a, Real b, Real L0, int layers, bool low, bool high, std::vector<Real>& pos,
               std::vector<char>& is_wall) {
  if (low)
    for (int k = layers - 1; k >= 0; --k) {
      pos.push_back(a - (k + Real(0.5)) * L0);
      is_wall.push_back(1);
    }
  for (Real p : lattice_positions(a, b, L0)) {
    pos.push_back(p);
    is_wall.push_back(0);
  }
  if (high)
    for (int k = 0; k < layers; ++k) {
      pos.push_back(b + (k + Real(0.5)) * L0);
      is_wall.push_back(1);
    }
}

void lay_out_wall(const Wall& w, int source, Real L0, std::vector<LatticeSite>& sites) {
  std::vector<Real> xs, ys;
  std::vector<char> wall_x, wall_y;
  wall_axis(w.min[0], w.max[0], L0, w.layers, w.left, w.right, xs, wall_x);
  wall_axis(w.min[1], w.max[1], L0, w.layers, w.bottom, w.top, ys, wall_y);
  // A site belongs to the wall when it lies in a wall column or a wall row; corner sites (in
  // both) exist only when both adjacent sides are walls, since only then both lists hold them.
  for (std::size_t j = 0; j < ys.size(); ++j)
    for (std::size_t i = 0; i < xs.size(); ++i) {
      if (!wall_x[i] && !wall_y[j]) continue;
      // The wall surface is the inner rectangle's boundary: its nearest point gives the depth
      // and the normal (diagonal at corners).
      LatticeSite s{xs[i], ys[j], source};
      const Real px = std::fmin(std::fmax(s.x, w.min[0]), w.max[0]);
      const Real py = std::fmin(std::fmax(s.y, w.min[1]), w.max[1]);
      s.depth = std::hypot(px - s.x, py - s.y);
      if (s.depth > 0) {
        s.nx = (px - s.x) / s.depth;
        s.ny = (py - s.y) / s.depth;
      }
      sites.push_back(s);
    }
}

// " (its circle 3 (x, y), pack.csv line 7)" for a site of a circles block, "" otherwise.
std::string circle_of(const Scene& scene, const LatticeSite& s) {
  if (s.part < 0 || s.source >= static_cast<int>(scene.blocks.size())) return "";
  const Block& b = scene.blocks[static_cast<std::size_t>(s.source)];
  const CircleShape& c = b.circles.at(static_cast<std::size_t>(s.part));
  const std::string circle =
      "circle " + std::to_string(s.part) + " " + point(c.center[0], c.center[1]);
  if (b.circles_file.empty() || c.line == 0) return " (its " + circle + ")";
  return " (its " + circle + ", " + b.circles_file + " line " + std::to_string(c.line) + ")";
}

[[noreturn]] void fail_at(const Scene& scene, int source, const std::string& what) {
  throw make_scene_error(source_location(scene, source), what);
}

}  // namespace

std::vector<Real> lattice_positions(Real a, Real b, Real spacing) {
  std::vector<Real> out;
  if (!(spacing > 0) || !(b > a)) return out;
  const Real count = std::floor((b - a) / spacing + count_tolerance);
  if (count < 1 || count > 1e9) return out;
  const auto n = static_cast<long>(count);
  Real shift = ((b - a) - n * spacing) / 2;
  if (std::fabs(shift) < count_tolerance * spacing) shift = 0;
  out.reserve(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) out.push_back(a + shift + (i + Real(0.5)) * spacing);
  return out;
}

std::vector<LatticeSite> lay_out_lattice(const Scene& scene) {
  std::vector<LatticeSite> sites;
  const Real L0 = scene.spacing;
  int source = 0;
  for (const Block& b : scene.blocks) lay_out_block(b, source++, L0, sites);
  for (const Wall& w : scene.walls) lay_out_wall(w, source++, L0, sites);
  leave_out_sites_at_solids(scene, sites);
  return sites;
}

std::string source_name(const Scene& scene, int source) {
  const auto nb = static_cast<int>(scene.blocks.size());
  if (source < nb) return "block '" + scene.blocks[static_cast<std::size_t>(source)].name + "'";
  return "wall '" + scene.walls[static_cast<std::size_t>(source - nb)].name + "'";
}

SourceLocation source_location(const Scene& scene, int source) {
  const auto nb = static_cast<int>(scene.blocks.size());
  SourceLocation where = source < nb ? scene.blocks[static_cast<std::size_t>(source)].where
                                     : scene.walls[static_cast<std::size_t>(source - nb)].where;
  if (where.file.empty()) where.file = scene.file;
  return where;
}

void check_lattice(const Scene& scene, const std::vector<LatticeSite>& sites) {
  const Real L0 = scene.spacing;
  const int sources = static_cast<int>(scene.blocks.size() + scene.walls.size());

  // Every block and wall holds particles.
  std::vector<std::size_t> count(static_cast<std::size_t>(sources), 0);
  for (const auto& s : sites) ++count[static_cast<std::size_t>(s.source)];
  for (int k = 0; k < sources; ++k)
    if (count[static_cast<std::size_t>(k)] == 0)
      fail_at(scene, k,
              source_name(scene, k) +
                  " holds no particles: it is smaller than the lattice "
                  "spacing " +
                  detail::format_real(L0) + " m (a side of length W holds floor(W/spacing) sites)");

  // Every site lies in the domain.
  const Box& d = scene.domain;
  const Real tol = inside_tolerance * L0;
  for (const auto& s : sites)
    if (!(s.x >= d.xmin - tol && s.x <= d.xmax + tol && s.y >= d.ymin - tol && s.y <= d.ymax + tol))
      fail_at(scene, s.source,
              source_name(scene, s.source) + " places a particle at " + point(s.x, s.y) +
                  ", outside the domain [" + detail::format_real(d.xmin) + ", " +
                  detail::format_real(d.xmax) + "] x [" + detail::format_real(d.ymin) + ", " +
                  detail::format_real(d.ymax) + "]");

  // No two sites of different sources closer than L0/2: sort into cells of at least L0/2, so
  // such a pair lies in the same or adjacent cells.
  const Real min_distance = Real(0.5) * L0;
  const Real lx = d.xmax - d.xmin, ly = d.ymax - d.ymin;
  auto cells_along = [&](Real length, bool periodic) -> long long {
    if (!periodic) return std::numeric_limits<long long>::max();
    return std::max<long long>(1, static_cast<long long>(std::floor(length / min_distance)));
  };
  const long long nx = cells_along(lx, scene.periodic_x), ny = cells_along(ly, scene.periodic_y);
  const Real cell_x = scene.periodic_x ? lx / static_cast<Real>(nx) : min_distance;
  const Real cell_y = scene.periodic_y ? ly / static_cast<Real>(ny) : min_distance;
  auto cell = [](Real offset, Real size, long long n, bool periodic) {
    auto c = static_cast<long long>(std::floor(offset / size));
    if (periodic) c = ((c % n) + n) % n;
    return c;
  };
  using Key = std::tuple<long long, long long, std::size_t>;  // (row, column, site)
  std::vector<Key> keys(sites.size());
  for (std::size_t i = 0; i < sites.size(); ++i)
    keys[i] = Key{cell(sites[i].y - d.ymin, cell_y, ny, scene.periodic_y),
                  cell(sites[i].x - d.xmin, cell_x, nx, scene.periodic_x), i};
  std::vector<Key> sorted = keys;
  std::sort(sorted.begin(), sorted.end());

  auto separation = [&](const LatticeSite& a, const LatticeSite& b) {
    Real dx = a.x - b.x, dy = a.y - b.y;
    if (scene.periodic_x) dx -= lx * std::round(dx / lx);
    if (scene.periodic_y) dy -= ly * std::round(dy / ly);
    return std::sqrt(dx * dx + dy * dy);
  };
  auto neighbour = [](long long c, int step, long long n, bool periodic) {
    c += step;
    if (periodic) c = ((c % n) + n) % n;
    return c;
  };
  // The first site (in creation order) too close to an earlier site of another source.
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const auto [row, column, self] = keys[i];
    std::size_t partner = sites.size();
    Real partner_distance = min_distance * (1 - 1e-9);
    std::vector<std::pair<long long, long long>> visited;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const auto r = neighbour(row, dy, ny, scene.periodic_y);
        const auto c = neighbour(column, dx, nx, scene.periodic_x);
        if (std::find(visited.begin(), visited.end(), std::make_pair(r, c)) != visited.end())
          continue;  // a short period maps several stencil cells onto one
        visited.emplace_back(r, c);
        for (auto it = std::lower_bound(sorted.begin(), sorted.end(), Key{r, c, 0});
             it != sorted.end() && std::get<0>(*it) == r && std::get<1>(*it) == c; ++it) {
          const std::size_t j = std::get<2>(*it);
          if (j >= self || sites[j].source == sites[self].source) continue;
          const Real dist = separation(sites[self], sites[j]);
          if (dist < partner_distance) {
            partner_distance = dist;
            partner = j;
          }
        }
      }
    if (partner == sites.size()) continue;
    const LatticeSite& a = sites[self];
    const LatticeSite& b = sites[partner];
    const SourceLocation other = source_location(scene, b.source);
    fail_at(scene, a.source,
            source_name(scene, a.source) + circle_of(scene, a) + " overlaps " +
                source_name(scene, b.source) + circle_of(scene, b) +
                (other.line > 0 ? " (line " + std::to_string(other.line) + ")" : "") +
                ": their particles at " + point(a.x, a.y) + " and " + point(b.x, b.y) + " are " +
                detail::format_short(partner_distance) +
                " m apart, closer than half the spacing (" + detail::format_real(min_distance) +
                " m); move or shrink one of them");
  }
}

ParticleState<Kokkos::HostSpace> build_particles(const Scene& scene) {
  const std::vector<LatticeSite> sites = lay_out_lattice(scene);
  check_lattice(scene, sites);

  ParticleState<Kokkos::HostSpace> state(sites.size());
  const auto nb = static_cast<int>(scene.blocks.size());
  const Real area = scene.spacing * scene.spacing;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const LatticeSite& s = sites[i];
    int material = 0, group = -1;
    ParticleKind kind = ParticleKind::solid;
    Vec2 velocity{0, 0};
    if (s.source < nb) {
      const Block& b = scene.blocks[static_cast<std::size_t>(s.source)];
      material = b.material;
      group = b.group;
      kind = b.kind;
      velocity = b.velocity;
    } else {
      const Wall& w = scene.walls[static_cast<std::size_t>(s.source - nb)];
      material = w.material;
      group = w.group;
    }
    const Real rho0 = scene.materials.at(static_cast<std::size_t>(material)).density;
    state.x(i) = s.x;
    state.y(i) = s.y;
    state.vx(i) = velocity[0];
    state.vy(i) = velocity[1];
    state.ax(i) = 0;
    state.ay(i) = 0;
    state.rho(i) = rho0;
    state.p(i) = 0;
    state.mass(i) = rho0 * (s.area > 0 ? s.area : area);
    state.surface_nx(i) = s.nx;
    state.surface_ny(i) = s.ny;
    state.surface_depth(i) = s.depth;
    state.material(i) = material;
    state.kind(i) = static_cast<int>(kind);
    state.group(i) = group;
    state.id(i) = static_cast<int>(i);
  }
  return state;
}

}  // namespace capsph
