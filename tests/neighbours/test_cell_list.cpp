// Neighbour search (src/neighbours): CellList + for_each_neighbour against an O(N^2) brute-force
// list, as Cabana's neighbor_unit_test.hpp checks its LinkedCellList.
//
// Exactness. Without a periodic image the pair loop computes r = x_i - x_j with the same
// floating-point operations as the brute force, so the pair sets must agree exactly and rx, ry
// bitwise. Across a periodic boundary the loop computes x_i - (x_j +- L) from wrapped positions,
// the brute force the minimum image x_i - x_j - L round((x_i - x_j) / L) of the unwrapped ones.
// The two differ by a few roundings of coordinates no larger than `scale` (the largest |coordinate|
// involved), i.e. by ~1e-15 scale; image components are compared to 1e-12 scale (a factor ~500 of
// margin, still far below any physical length). A pair whose image distance lies within that
// rounding band of the cut-off could fall either way; the data below have none, which is checked.
// Over 400 lines: every traversal (gather, symmetric sweep, contact lists, skin) is checked
// against the same brute force and lattice generators, which live once at the top.
#include "neighbours/pair_loop.hpp"
#include "support/backends.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace capsph;

struct Points {
  std::vector<double> x, y;
  void add(double px, double py) {
    x.push_back(px);
    y.push_back(py);
  }
  int size() const { return static_cast<int>(x.size()); }
};

struct Pair {
  int i, j;
  double rx, ry;
};
bool by_index(const Pair& a, const Pair& b) { return a.i < b.i || (a.i == b.i && a.j < b.j); }

std::string full(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// A state whose positions are the points and whose id is the creation index.
template <class MemorySpace>
ParticleState<MemorySpace> make_state(const Points& p) {
  ParticleState<Kokkos::HostSpace> host(p.x.size());
  for (int k = 0; k < p.size(); ++k) {
    host.x(k) = p.x[k];
    host.y(k) = p.y[k];
    host.mass(k) = 1;
    host.id(k) = k;
  }
  ParticleState<MemorySpace> state;
  deep_copy_state(state, host);
  return state;
}

template <class MemorySpace>
Points positions_of(const ParticleState<MemorySpace>& state) {
  const auto host = create_host_copy(state);
  Points p;
  for (std::size_t k = 0; k < host.size(); ++k) p.add(host.x(k), host.y(k));
  return p;
}

// --- The pairs the cell list reports, gathered on the backend under test (count, then fill).

struct CountingVisitor {
  int count = 0;
  KOKKOS_INLINE_FUNCTION void operator()(int, Real, Real, Real) { ++count; }
};

template <class MemorySpace>
struct RecordingVisitor {
  Kokkos::View<int*, MemorySpace> j;
  Kokkos::View<Real*, MemorySpace> rx, ry;
  int next;
  KOKKOS_INLINE_FUNCTION void operator()(const int jj, const Real dx, const Real dy, Real) {
    j(next) = jj;
    rx(next) = dx;
    ry(next) = dy;
    ++next;
  }
};

template <class MemorySpace>
struct CountNeighbours {
  CellListView<MemorySpace> cells;
  Kokkos::View<Real*, MemorySpace> x, y;
  Real cutoff2;
  Kokkos::View<int*, MemorySpace> count;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    CountingVisitor visit;
    // No query from a NaN position (the solver stops on the build's report first).
    if (x(i) == x(i) && y(i) == y(i)) for_each_neighbour(cells, x, y, x(i), y(i), cutoff2, visit);
    count(i) = visit.count;
  }
};

template <class MemorySpace>
struct RecordNeighbours {
  CellListView<MemorySpace> cells;
  Kokkos::View<Real*, MemorySpace> x, y;
  Real cutoff2;
  Kokkos::View<int*, MemorySpace> offset, j;
  Kokkos::View<Real*, MemorySpace> rx, ry;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    RecordingVisitor<MemorySpace> visit{j, rx, ry, offset(i)};
    if (x(i) == x(i) && y(i) == y(i)) for_each_neighbour(cells, x, y, x(i), y(i), cutoff2, visit);
  }
};

// Every (i, j, rx, ry) for_each_neighbour visits, for query points of the particles themselves.
template <class ExecSpace>
std::vector<Pair> neighbour_pairs(const CellList<ExecSpace>& list,
                                  const ParticleState<typename ExecSpace::memory_space>& state,
                                  const Real cutoff) {
  using Space = typename ExecSpace::memory_space;
  const int n = static_cast<int>(state.size());
  Kokkos::View<int*, Space> count("count", n);
  Kokkos::parallel_for(
      Kokkos::RangePolicy<ExecSpace>(0, n),
      CountNeighbours<Space>{list.view(), state.x, state.y, cutoff * cutoff, count});
  const auto count_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), count);
  Kokkos::View<int*, Space> offset("offset", n + 1);
  auto offset_h = Kokkos::create_mirror_view(offset);
  for (int i = 0; i < n; ++i) offset_h(i + 1) = offset_h(i) + count_h(i);
  Kokkos::deep_copy(offset, offset_h);
  const int total = offset_h(n);
  Kokkos::View<int*, Space> j("j", total);
  Kokkos::View<Real*, Space> rx("rx", total), ry("ry", total);
  Kokkos::parallel_for(
      Kokkos::RangePolicy<ExecSpace>(0, n),
      RecordNeighbours<Space>{list.view(), state.x, state.y, cutoff * cutoff, offset, j, rx, ry});
  const auto j_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), j);
  const auto rx_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rx);
  const auto ry_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), ry);
  std::vector<Pair> pairs;
  pairs.reserve(total);
  for (int i = 0; i < n; ++i)
    for (int k = offset_h(i); k < offset_h(i + 1); ++k)
      pairs.push_back({i, j_h(k), rx_h(k), ry_h(k)});
  return pairs;
}

// --- The brute-force reference.

struct Geometry {
  Box box;
  bool periodic_x, periodic_y;
};

struct Tally {
  int direct = 0, images = 0, in_band = 0;
};

// Compares the found pairs with all N^2 pairs of the original (unwrapped) points; `wrapped` are
// the positions after the build (equal to the original ones in bounded directions).
Tally expect_brute_force_pairs(std::vector<Pair> found, const Points& original,
                               const Points& wrapped, const Geometry& geo, const Real cutoff) {
  const int n = original.size();
  const double lx = geo.box.xmax - geo.box.xmin, ly = geo.box.ymax - geo.box.ymin;
  const double cutoff2 = cutoff * cutoff;
  double scale = std::max({std::fabs(geo.box.xmin), std::fabs(geo.box.xmax),
                           std::fabs(geo.box.ymin), std::fabs(geo.box.ymax)});
  for (int k = 0; k < n; ++k)
    scale = std::max({scale, std::fabs(original.x[k]), std::fabs(original.y[k])});
  const double tol = 1e-12 * scale;  // see the header
  // r^2 moves by at most 2 (|rx| + |ry|) tol <= 2 sqrt(2) r tol when each component moves by tol.
  const double band = 4 * cutoff * tol;

  std::sort(found.begin(), found.end(), by_index);
  int duplicates = 0;
  for (std::size_t k = 1; k < found.size(); ++k)
    if (found[k].i == found[k - 1].i && found[k].j == found[k - 1].j) ++duplicates;
  EXPECT_EQ(duplicates, 0) << "a neighbour was visited twice";
  std::vector<char> matched(found.size(), 0);
  auto lookup = [&found](int i, int j) -> long {
    const Pair key{i, j, 0, 0};
    auto it = std::lower_bound(found.begin(), found.end(), key, by_index);
    return (it != found.end() && it->i == i && it->j == j) ? it - found.begin() : -1;
  };

  Tally tally;
  int failures = 0;
  auto fail = [&failures](const std::string& what) {
    if (++failures <= 10) ADD_FAILURE() << what;
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double dx = wrapped.x[i] - wrapped.x[j], dy = wrapped.y[i] - wrapped.y[j];
      if (dx * dx + dy * dy < cutoff2) {  // no image involved: exact
        ++tally.direct;
        const long k = lookup(i, j);
        if (k < 0) {
          fail("missed pair " + std::to_string(i) + "," + std::to_string(j) + " at x_i = (" +
               full(wrapped.x[i]) + ", " + full(wrapped.y[i]) +
               "), r = " + full(std::sqrt(dx * dx + dy * dy)));
          continue;
        }
        matched[k] = 1;
        if (found[k].rx != dx || found[k].ry != dy)
          fail("pair " + std::to_string(i) + "," + std::to_string(j) + ": r not bitwise equal");
        continue;
      }
      if (!geo.periodic_x && !geo.periodic_y) continue;
      double mx = original.x[i] - original.x[j], my = original.y[i] - original.y[j];
      if (geo.periodic_x) mx -= lx * std::round(mx / lx);
      if (geo.periodic_y) my -= ly * std::round(my / ly);
      const double r2 = mx * mx + my * my;
      if (r2 >= cutoff2 + band) continue;
      const bool ambiguous = r2 >= cutoff2 - band;
      tally.in_band += ambiguous;
      const long k = lookup(i, j);
      if (k < 0) {
        if (!ambiguous) fail("missed image pair " + std::to_string(i) + "," + std::to_string(j));
        continue;
      }
      matched[k] = 1;
      ++tally.images;
      if (std::fabs(found[k].rx - mx) > tol || std::fabs(found[k].ry - my) > tol)
        fail("image pair " + std::to_string(i) + "," + std::to_string(j) +
             ": r differs from the minimum image");
    }
  for (std::size_t k = 0; k < found.size(); ++k)
    if (!matched[k])
      fail("spurious pair " + std::to_string(found[k].i) + "," + std::to_string(found[k].j) +
           " r = (" + full(found[k].rx) + ", " + full(found[k].ry) + ")");
  EXPECT_EQ(failures, 0) << "pairs compared: " << found.size();
  return tally;
}

// --- Point sets.

enum class Distribution { lattice, uniform, clustered };
const char* name_of(Distribution d) {
  switch (d) {
    case Distribution::lattice:
      return "lattice";
    case Distribution::uniform:
      return "uniform";
    case Distribution::clustered:
      return "clustered";
  }
  return "?";
}

// Points exactly on the edges, within 1e-12 and one ulp inside them, and (periodic sides only)
// just outside them, in every combination, plus each of these values with a random other
// coordinate.
void add_edge_points(Points& p, const Geometry& g, std::mt19937& rng) {
  auto edge_values = [](double lo, double hi, bool periodic) {
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> v{lo, lo + 1e-12, std::nextafter(lo, inf),
                          hi, hi - 1e-12, std::nextafter(hi, -inf)};
    if (periodic) {
      v.push_back(lo - 1e-12);
      v.push_back(hi + 1e-12);
      v.push_back(std::nextafter(lo, -inf));
    }
    return v;
  };
  const auto xs = edge_values(g.box.xmin, g.box.xmax, g.periodic_x);
  const auto ys = edge_values(g.box.ymin, g.box.ymax, g.periodic_y);
  std::uniform_real_distribution<double> ux(g.box.xmin, g.box.xmax), uy(g.box.ymin, g.box.ymax);
  for (double x : xs)
    for (double y : ys) p.add(x, y);
  for (double x : xs) p.add(x, uy(rng));
  for (double y : ys) p.add(ux(rng), y);
}

Points make_points(Distribution d, const Geometry& g, std::mt19937& rng) {
  const Box& b = g.box;
  const double lx = b.xmax - b.xmin, ly = b.ymax - b.ymin;
  Points p;
  if (d == Distribution::lattice) {
    // Tiles both periods (2.0 = 35 spacings, 1.2 = 21); no lattice distance is within 3 % of
    // either cut-off, so no image pair falls in the rounding band; some sites lie on cell edges.
    const double spacing = 0.4 / 7;
    const int nx = static_cast<int>(std::lround(lx / spacing));
    const int ny = static_cast<int>(std::lround(ly / spacing));
    for (int r = 0; r < ny; ++r)
      for (int c = 0; c < nx; ++c)
        p.add(b.xmin + (c + 0.5) * spacing, b.ymin + (r + 0.5) * spacing);
  } else if (d == Distribution::uniform) {
    // Periodic coordinates are drawn over three periods, so the build has to wrap most of them.
    std::uniform_real_distribution<double> ux(g.periodic_x ? b.xmin - lx : b.xmin,
                                              g.periodic_x ? b.xmax + lx : b.xmax);
    std::uniform_real_distribution<double> uy(g.periodic_y ? b.ymin - ly : b.ymin,
                                              g.periodic_y ? b.ymax + ly : b.ymax);
    for (int k = 0; k < 1500; ++k) p.add(ux(rng), uy(rng));
  } else {
    // Gaussian clusters 100 times narrower than a cell (~120 particles in one cell), some centred
    // on corners and edges so that they straddle periodic boundaries.
    const double sigma = 0.002;
    std::uniform_real_distribution<double> ux(b.xmin, b.xmax), uy(b.ymin, b.ymax);
    std::vector<std::pair<double, double>> centres{{b.xmin, b.ymin},
                                                   {b.xmax, b.ymax},
                                                   {b.xmin, 0.5 * (b.ymin + b.ymax)},
                                                   {0.5 * (b.xmin + b.xmax), b.ymax}};
    for (int k = 0; k < 6; ++k) centres.emplace_back(ux(rng), uy(rng));
    std::normal_distribution<double> gauss(0.0, sigma);
    for (const auto& c : centres)
      for (int k = 0; k < 120; ++k) {
        double x, y;
        do {  // bounded sides: redraw points that fall outside
          x = c.first + gauss(rng);
          y = c.second + gauss(rng);
        } while ((!g.periodic_x && (x < b.xmin || x > b.xmax)) ||
                 (!g.periodic_y && (y < b.ymin || y > b.ymax)));
        p.add(x, y);
      }
  }
  add_edge_points(p, g, rng);
  return p;
}

template <class ExecSpace>
class CellListTest : public ::testing::Test {};
TYPED_TEST_SUITE(CellListTest, capsph::testing::Backends, capsph::testing::BackendName);

// Builds the list for the points and checks it against the brute force at two cut-offs: the
// grid's largest (equal to the cell size) and a smaller one.
template <class ExecSpace>
void check_against_brute_force(const Points& points, const Geometry& geo, const Real grid_cutoff) {
  using Space = typename ExecSpace::memory_space;
  const CellGrid grid = make_cell_grid(geo.box, grid_cutoff, geo.periodic_x, geo.periodic_y);
  auto state = make_state<Space>(points);
  CellList<ExecSpace> list;
  const CellListReport report = list.build(grid, state);
  EXPECT_EQ(report.outside_count, 0) << "particle " << report.first_outside << " flagged";
  const Points wrapped = positions_of(state);
  for (const Real cutoff : {grid.max_cutoff(), 0.55 * grid.max_cutoff()}) {
    SCOPED_TRACE("cut-off " + std::to_string(cutoff) + ", cells " + std::to_string(grid.nx) +
                 " x " + std::to_string(grid.ny) + " of " + std::to_string(grid.cell_x_size) +
                 " x " + std::to_string(grid.cell_y_size));
    const Tally t = expect_brute_force_pairs(neighbour_pairs(list, state, cutoff), points, wrapped,
                                             geo, cutoff);
    EXPECT_GT(t.direct, points.size());  // more than the self pairs: the test has content
    if (geo.periodic_x || geo.periodic_y) {
      EXPECT_GT(t.images, 0);
    }
    // The data are chosen so that no pair lies in the rounding band: the sets then agree exactly
    // across periodic boundaries too.
    EXPECT_EQ(t.in_band, 0);
  }
}

TYPED_TEST(CellListTest, PairsMatchBruteForce) {
  const Box box{-0.7, 0.25, 1.3, 1.45};  // cut-off 0.2: 10 x 6 cells of exactly the cut-off
  std::mt19937 rng(2024);
  for (const Distribution d :
       {Distribution::lattice, Distribution::uniform, Distribution::clustered})
    for (const bool px : {false, true})
      for (const bool py : {false, true}) {
        const Geometry geo{box, px, py};
        SCOPED_TRACE(std::string(name_of(d)) + (px ? " periodic x" : " bounded x") +
                     (py ? " periodic y" : " bounded y"));
        check_against_brute_force<TypeParam>(make_points(d, geo, rng), geo, 0.2);
      }
}

// Pairs one ulp closer than the cut-off across every cell boundary, with the cut-off equal to
// the cell size: a search that works in exact arithmetic but bins by floor((x - x0) / size) in
// floating point puts such a pair two columns apart where a cell's computed width falls short
// of the cut-off (at x = 0.8 for these cells of 0.1).
//
// DISABLED: fails with the current make_cell_grid, which sizes cells to exactly the cut-off;
// enable with the fix proposed in the foundation report (cells a relative 1e-9 wider).
TYPED_TEST(CellListTest, PairsAtTheCutoffAcrossCellBoundaries) {
  const Real cutoff = 0.1;
  for (const bool px : {false, true}) {
    const Geometry geo{Box{0.0, 0.0, 2.0, 1.0}, px, false};
    SCOPED_TRACE(px ? "periodic x" : "bounded x");
    const CellGrid grid = make_cell_grid(geo.box, cutoff, px, false);
    Points points;
    const double inf = std::numeric_limits<double>::infinity();
    for (int k = 1; k < grid.nx; ++k) {
      // j: the last double binned left of boundary k; i: the last double within the cut-off of j.
      double xj = grid.x0 + k * grid.cell_x_size;
      while (grid.cell_column(xj) >= k) xj = std::nextafter(xj, -inf);
      while (grid.cell_column(std::nextafter(xj, inf)) < k) xj = std::nextafter(xj, inf);
      double xi = xj + cutoff;
      while (!(xi - xj < cutoff)) xi = std::nextafter(xi, -inf);
      while (std::nextafter(xi, inf) - xj < cutoff) xi = std::nextafter(xi, inf);
      points.add(xj, 0.5);  // one row: the pairs of adjacent boundaries are compared too
      points.add(xi, 0.5);
    }
    using Space = typename TypeParam::memory_space;
    auto state = make_state<Space>(points);
    CellList<TypeParam> list;
    list.build(grid, state);
    expect_brute_force_pairs(neighbour_pairs(list, state, cutoff), points, positions_of(state), geo,
                             cutoff);
  }
}

// --- Particles outside the domain, wrapping, invalid grids.

template <class ExecSpace>
void check_cell_list_is_a_partition(const CellList<ExecSpace>& list, const Points& points) {
  const auto begin = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.cell_begin());
  const auto particles =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.cell_particles());
  const CellGrid& g = list.grid();
  const int n = points.size();
  ASSERT_EQ(static_cast<int>(begin.extent(0)), g.num_cells() + 1);
  ASSERT_EQ(static_cast<int>(particles.extent(0)), n);
  EXPECT_EQ(begin(0), 0);
  EXPECT_EQ(begin(g.num_cells()), n);
  std::vector<int> seen(n, 0);
  for (int c = 0; c < g.num_cells(); ++c) {
    ASSERT_LE(begin(c), begin(c + 1));
    for (int k = begin(c); k < begin(c + 1); ++k) {
      const int i = particles(k);
      ASSERT_GE(i, 0);
      ASSERT_LT(i, n);
      ++seen[i];
      if (k > begin(c)) {
        EXPECT_LT(particles(k - 1), i) << "cell " << c << " not ascending";
      }
      const double x = points.x[i], y = points.y[i];
      if (x == x && y == y) {
        EXPECT_EQ(g.cell_of(x, y), c) << "particle " << i;
      }
    }
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), n) << "every particle exactly once";
}

TYPED_TEST(CellListTest, ParticlesOutsideBoundedSidesAreReported) {
  using Space = typename TypeParam::memory_space;
  const Box box{0.0, 0.0, 1.0, 1.0};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const bool py : {false, true}) {
    SCOPED_TRACE(py ? "periodic y" : "bounded y");
    const CellGrid grid = make_cell_grid(box, 0.1, false, py);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Points points;
    for (int k = 0; k < 300; ++k) points.add(u(rng), u(rng));
    // On the edges (inside, indices 0-3), then outside: beyond a bounded side (x, and y when it is
    // bounded), far away, NaN.
    points.x[0] = 0.0;
    points.x[1] = 1.0;
    points.y[2] = 0.0;
    points.y[3] = 1.0;
    int expected = 0, first = -1;
    auto put = [&](int k, double x, double y, bool outside) {
      points.x[k] = x;
      points.y[k] = y;
      if (outside && (first < 0 || k < first)) first = k;
      expected += outside;
    };
    put(211, -7.5, 0.5, true);
    put(17, 1.0 + 1e-12, 0.5, true);
    put(40, 0.5, 1.0 + 1e-12, !py);
    put(41, 0.5, -3.25, !py);
    put(99, 250.0, -250.0, true);
    put(120, nan, 0.5, true);
    put(121, 0.5, nan, true);
    // A blown-up particle: beyond int's range in cells (see the report on cell_column), or
    // infinite (wrapping an infinite coordinate gives NaN, reported too).
    put(150, inf, 0.5, true);
    put(151, -1e300, 0.5, true);
    put(152, 0.5, -inf, true);
    put(153, 0.5, 1e300, !py);
    auto state = make_state<Space>(points);
    CellList<TypeParam> list;
    const CellListReport report = list.build(grid, state);
    EXPECT_EQ(report.outside_count, expected);
    EXPECT_EQ(report.first_outside, first);
    const Points after = positions_of(state);
    check_cell_list_is_a_partition(list, after);
    // The pair loop stays in range from every (finite) query point, even outside the grid.
    const auto pairs = neighbour_pairs(list, state, 0.1);
    for (const Pair& p : pairs) {
      ASSERT_GE(p.j, 0);
      ASSERT_LT(p.j, points.size());
    }
  }
}

TYPED_TEST(CellListTest, PeriodicPositionsAreWrapped) {
  using Space = typename TypeParam::memory_space;
  const Box box{-0.7, 0.0, 1.3, 1.0};
  const double lx = box.xmax - box.xmin, inf = std::numeric_limits<double>::infinity();
  const CellGrid grid = make_cell_grid(box, 0.3, true, false);
  Points points;
  for (double x :
       {box.xmin, box.xmax, box.xmin - 1e-12, box.xmax + 1e-12, std::nextafter(box.xmax, -inf),
        std::nextafter(box.xmin, -inf), box.xmin - 2.5 * lx, box.xmax + 7.25 * lx, 0.3, -1e3, 1e3})
    points.add(x, 0.37);
  auto state = make_state<Space>(points);
  CellList<TypeParam> list;
  EXPECT_EQ(list.build(grid, state).outside_count, 0);
  const Points after = positions_of(state);
  for (int k = 0; k < points.size(); ++k) {
    SCOPED_TRACE("x = " + std::to_string(points.x[k]));
    EXPECT_GE(after.x[k], grid.x0);
    EXPECT_LT(after.x[k], grid.x0 + grid.length_x);
    // Moved by whole periods: x - L floor(...) rounds a few times at the size of |x| and L.
    const double shift = after.x[k] - points.x[k];
    const double eps = std::numeric_limits<double>::epsilon();
    EXPECT_NEAR(shift, lx * std::round(shift / lx), 8 * eps * (std::fabs(points.x[k]) + lx));
    EXPECT_EQ(after.y[k], points.y[k]);  // bounded direction untouched
  }
  check_cell_list_is_a_partition(list, after);
}

TEST(CellGrid, RejectsInvalidDomains) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(make_cell_grid(Box{0, 0, 0, 1}, 0.1, false, false), std::invalid_argument);
  EXPECT_THROW(make_cell_grid(Box{0, 1, 1, 1}, 0.1, false, false), std::invalid_argument);
  EXPECT_THROW(make_cell_grid(Box{0, 0, 1, -1}, 0.1, false, false), std::invalid_argument);
  EXPECT_THROW(make_cell_grid(Box{0, 0, nan, 1}, 0.1, false, false), std::invalid_argument);
  EXPECT_THROW(make_cell_grid(Box{0, 0, 1, 1}, 0.0, false, false), std::invalid_argument);
  // A period must hold at least 3 cut-offs, so no cell appears twice in a stencil.
  EXPECT_THROW(make_cell_grid(Box{0, 0, 2.9, 10}, 1.0, true, false), std::invalid_argument);
  EXPECT_THROW(make_cell_grid(Box{0, 0, 10, 2.5}, 1.0, false, true), std::invalid_argument);
  EXPECT_NO_THROW(make_cell_grid(Box{0, 0, 2.9, 2.5}, 1.0, false, false));  // bounded: fine
  const CellGrid g = make_cell_grid(Box{0, 0, 3.5, 10}, 1.0, true, true);
  EXPECT_EQ(g.nx, 3);
  EXPECT_GE(g.cell_x_size, 1.0);
  EXPECT_GE(g.cell_y_size, 1.0);
  EXPECT_DOUBLE_EQ(g.nx * g.cell_x_size, 3.5);  // cells tile the period
}

// --- Determinism and reordering.

template <class ExecSpace>
std::pair<std::vector<int>, std::vector<int>> cell_arrays(const CellList<ExecSpace>& list) {
  const auto b = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.cell_begin());
  const auto p = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.cell_particles());
  return {std::vector<int>(b.data(), b.data() + b.extent(0)),
          std::vector<int>(p.data(), p.data() + p.extent(0))};
}

// Clustered points (hundreds per cell, so the atomic fill interleaves threads) plus uniform ones.
Points mixed_points(const Geometry& geo, std::mt19937& rng) {
  Points p = make_points(Distribution::clustered, geo, rng);
  const Points u = make_points(Distribution::uniform, geo, rng);
  for (int k = 0; k < u.size(); ++k) p.add(u.x[k], u.y[k]);
  for (int k = 0; k < 400; ++k) p.add(0.3 + 1e-3 * (k % 5), 0.8 + 1e-3 * (k % 8));  // coincident
  return p;
}

TYPED_TEST(CellListTest, CellListIsTheSameAsOnSerial) {
  const Geometry geo{Box{-0.7, 0.25, 1.3, 1.45}, true, false};
  std::mt19937 rng(11);
  const Points points = mixed_points(geo, rng);
  const CellGrid grid = make_cell_grid(geo.box, 0.2, geo.periodic_x, geo.periodic_y);

  auto state = make_state<typename TypeParam::memory_space>(points);
  CellList<TypeParam> list;
  list.build(grid, state);
  const auto ours = cell_arrays(list);
  list.build(grid, state);  // and again: run to run
  EXPECT_EQ(cell_arrays(list), ours);

  // On a GPU: against a second list built there (support/backends.hpp: BitwiseReference); its
  // compiler may fuse the periodic wrap's x - L floor(...) into one rounding.
  using Reference = capsph::testing::BitwiseReference<TypeParam>;
  auto serial_state = make_state<typename Reference::memory_space>(points);
  CellList<Reference> serial;
  serial.build(grid, serial_state);
  const auto reference = cell_arrays(serial);
  EXPECT_EQ(ours.first, reference.first);
  EXPECT_EQ(ours.second, reference.second);
}

// Fills every field with a value that encodes (particle, field), so a mixed-up field shows.
void fill_distinct(ParticleState<Kokkos::HostSpace>& s) {
  int field = 0;
  s.for_each_field([&field, &s](const char* name, auto& view) {
    if (std::string(name) == "x" || std::string(name) == "y" || std::string(name) == "id") {
      ++field;
      return;
    }
    using T = typename std::decay_t<decltype(view)>::value_type;
    for (std::size_t k = 0; k < s.size(); ++k) view(k) = static_cast<T>(1000 * (k + 1) + field);
    ++field;
  });
}

TYPED_TEST(CellListTest, ReorderKeepsParticlesTogether) {
  using Space = typename TypeParam::memory_space;
  const Geometry geo{Box{-0.7, 0.25, 1.3, 1.45}, true, false};
  std::mt19937 rng(3);
  Points points = mixed_points(geo, rng);
  std::vector<int> order(points.size());
  for (int k = 0; k < points.size(); ++k) order[k] = k;
  std::shuffle(order.begin(), order.end(), rng);  // far from cell order
  Points shuffled;
  for (int k : order) shuffled.add(points.x[k], points.y[k]);

  auto host = create_host_copy(make_state<Space>(shuffled));
  fill_distinct(host);
  ParticleState<Space> state;
  deep_copy_state(state, host);
  const CellGrid grid = make_cell_grid(geo.box, 0.2, geo.periodic_x, geo.periodic_y);
  CellList<TypeParam> list;
  list.build(grid, state);
  const auto before = create_host_copy(state);  // positions wrapped
  const auto cells_before = cell_arrays(list);
  const Real cutoff = 0.15;
  std::vector<Pair> pairs_before = neighbour_pairs(list, state, cutoff);

  list.reorder(state);
  const auto after = create_host_copy(state);
  ASSERT_EQ(after.size(), before.size());
  // Particle k now is particle cell_particles[k] of before: every field moved with it.
  std::vector<int> where(before.size());  // index in `before` of each id
  for (std::size_t k = 0; k < before.size(); ++k) where[before.id(k)] = static_cast<int>(k);
  int mismatches = 0;
  for (std::size_t k = 0; k < after.size(); ++k) {
    const int old = where[after.id(k)];
    EXPECT_EQ(old, cells_before.second[k]);
    visit_fields(
        [&](const char* name, const auto& a, const auto& b) {
          if (!(a(k) == b(old)) && ++mismatches <= 10)
            ADD_FAILURE() << "field " << name << " of particle id " << after.id(k);
        },
        after, before);
  }
  EXPECT_EQ(mismatches, 0);

  // The list becomes the identity; a new build finds the same cells and identity order.
  const auto cells_after = cell_arrays(list);
  EXPECT_EQ(cells_after.first, cells_before.first);
  std::vector<int> identity(after.size());
  for (std::size_t k = 0; k < identity.size(); ++k) identity[k] = static_cast<int>(k);
  EXPECT_EQ(cells_after.second, identity);
  std::vector<Pair> pairs_stale = neighbour_pairs(list, state, cutoff);
  list.build(grid, state);
  EXPECT_EQ(cell_arrays(list), cells_after);

  // Same neighbour sets, named by id, with bitwise equal separations (positions moved bitwise).
  auto by_id = [](std::vector<Pair> pairs, const ParticleState<Kokkos::HostSpace>& s) {
    for (Pair& p : pairs) p = {s.id(p.i), s.id(p.j), p.rx, p.ry};
    std::sort(pairs.begin(), pairs.end(), by_index);
    return pairs;
  };
  const auto reference = by_id(pairs_before, before);
  auto expect_same = [&reference](const std::vector<Pair>& now) {
    ASSERT_EQ(now.size(), reference.size());
    for (std::size_t k = 0; k < now.size(); ++k) {
      ASSERT_EQ(now[k].i, reference[k].i);
      ASSERT_EQ(now[k].j, reference[k].j);
      ASSERT_EQ(now[k].rx, reference[k].rx);
      ASSERT_EQ(now[k].ry, reference[k].ry);
    }
  };
  {
    SCOPED_TRACE("list right after reorder");
    expect_same(by_id(pairs_stale, after));
  }
  {
    SCOPED_TRACE("list built again after reorder");
    expect_same(by_id(neighbour_pairs(list, state, cutoff), after));
  }
}

}  // namespace
