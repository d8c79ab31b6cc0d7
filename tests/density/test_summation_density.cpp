// Summation density, rho_i = sum_j m_j W(r_ij, h), the pair term kernels/density/density_pairs.hpp
// over the traversals of neighbours/pair_traversal.hpp on a list built by kind (every fifth
// particle solid, all contributing): the fluid pairs by the gather and by the symmetric sweep,
// then each fluid particle's solids, each solid's fluid and solid partners (the dynamic wall
// model's sums), against an O(N^2) sum and, on a lattice, against the lattice sum of the kernel.
//
// Tolerance 1e-13 relative. The cell list adds the same terms m_j W(r_ij) as the brute force in
// another order. For n positive terms the rounding error of either order is at most
// (n - 1) eps sum ~ 60 x 1.1e-16 ~ 7e-15 of the sum here (~50 neighbours). Across a periodic
// boundary the separation also differs by the rounding of x_j +- L, ~1e-16 of the domain size,
// which moves a term by |dW/dr| dr / W <= 2 r dr / h^2 ~ 1e-14 of itself (Gaussian, r < 3h).
// 1e-13 leaves a margin of ~10 over these bounds.
#include "density/density_pairs.hpp"
#include "smoothing/smoothing_kernel.hpp"
#include "support/backends.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace capsph;

constexpr double relative_tolerance = 1e-13;  // see the header

struct Particles {
  std::vector<double> x, y, mass;
  int size() const { return static_cast<int>(x.size()); }
};

struct Geometry {
  Box box;
  bool periodic_x, periodic_y;
};

template <class MemorySpace>
ParticleState<MemorySpace> make_state(const Particles& p) {
  ParticleState<Kokkos::HostSpace> host(p.x.size());
  for (int k = 0; k < p.size(); ++k) {
    host.x(k) = p.x[k];
    host.y(k) = p.y[k];
    host.mass(k) = p.mass[k];
    host.kind(k) = k % 5 == 0 ? static_cast<int>(ParticleKind::solid) : 0;  // all contribute
    host.id(k) = k;
  }
  ParticleState<MemorySpace> state;
  deep_copy_state(state, host);
  return state;
}

enum class Loop { gather, symmetric };

// The loops a backend runs: the symmetric sweep runs on CPU threads only.
template <class ExecSpace>
std::vector<Loop> loops_on() {
  if (capsph::testing::runs_on_host<ExecSpace>) return {Loop::gather, Loop::symmetric};
  return {Loop::gather};
}

// rho of every particle, by the cell list on ExecSpace with cells of support / rows_per_support
// high and support / columns_per_support wide, in the original particle order.
template <class ExecSpace, class Kernel>
std::vector<double> cell_list_density(const Kernel& w, const Particles& p, const Geometry& geo,
                                      int rows_per_support = 1, Loop loop = Loop::gather,
                                      int columns_per_support = 0) {
  using Space = typename ExecSpace::memory_space;
  auto state = make_state<Space>(p);
  if (columns_per_support == 0) columns_per_support = rows_per_support;
  const CellGrid grid =
      make_cell_grid(geo.box, w.support(), geo.periodic_x, geo.periodic_y,
                     w.support() / columns_per_support, w.support() / rows_per_support);
  CellList<ExecSpace> list;
  const CellListReport report = list.build_by_kind(grid, state);
  EXPECT_EQ(report.outside_count, 0);
  list.reorder(state);  // the pair terms read the state in cell order: fluid first
  int n_fluid = 0;
  for (int k = 0; k < p.size(); ++k) n_fluid += k % 5 != 0;
  const int n = p.size();
  Kokkos::parallel_for(Kokkos::RangePolicy<ExecSpace>(0, n),
                       SelfDensity<Space>{state.mass, state.rho, w.value(0.0)});
  const DensityPairs<Kernel, Space> pairs{w, state.x, state.y, state.mass, state.rho};
  const auto fluid = list.view(Segment::fluid), solid = list.view(Segment::solid);
  bool swept = false;
  if constexpr (capsph::testing::runs_on_host<ExecSpace>) {
    if (loop == Loop::symmetric) {
      sweep_pairs<ExecSpace>("density", pairs, fluid);
      swept = true;
    }
  }
  if (!swept) gather_pairs<ExecSpace>("density", pairs, fluid, 0, n_fluid, true);
  gather_pairs<ExecSpace>("density", pairs, solid, 0, n_fluid, false);
  gather_pairs<ExecSpace>("density", pairs, fluid, n_fluid, n, false);
  gather_pairs<ExecSpace>("density", pairs, solid, n_fluid, n, true);
  const auto host = create_host_copy(state);  // fences
  std::vector<double> rho(host.size());
  for (std::size_t k = 0; k < host.size(); ++k) rho[host.id(k)] = host.rho(k);
  return rho;
}

// The O(N^2) sum, with minimum images in periodic directions.
template <class Kernel>
std::vector<double> brute_force_density(const Kernel& w, const Particles& p, const Geometry& geo) {
  const double lx = geo.box.xmax - geo.box.xmin, ly = geo.box.ymax - geo.box.ymin;
  const double support2 = w.support() * w.support();
  std::vector<double> rho(p.size(), 0.0);
  for (int i = 0; i < p.size(); ++i)
    for (int j = 0; j < p.size(); ++j) {
      double rx = p.x[i] - p.x[j], ry = p.y[i] - p.y[j];
      if (geo.periodic_x) rx -= lx * std::round(rx / lx);
      if (geo.periodic_y) ry -= ly * std::round(ry / ly);
      const double r2 = rx * rx + ry * ry;
      if (r2 < support2) rho[i] += p.mass[j] * w.value(std::sqrt(r2));
    }
  return rho;
}

// A jittered lattice (spacing L0, +-0.3 L0) with masses rho0 L0^2 (0.5 .. 1.5), inside the box.
Particles jittered_lattice(const Box& b, double spacing, std::mt19937& rng) {
  std::uniform_real_distribution<double> jitter(-0.3 * spacing, 0.3 * spacing), scale(0.5, 1.5);
  const double rho0 = 1000;
  Particles p;
  for (double y = b.ymin + 0.5 * spacing; y < b.ymax; y += spacing)
    for (double x = b.xmin + 0.5 * spacing; x < b.xmax; x += spacing) {
      p.x.push_back(x + jitter(rng));
      p.y.push_back(y + jitter(rng));
      p.mass.push_back(rho0 * spacing * spacing * scale(rng));
    }
  return p;
}

template <class ExecSpace>
class SummationDensityTest : public ::testing::Test {};
TYPED_TEST_SUITE(SummationDensityTest, capsph::testing::Backends, capsph::testing::BackendName);

template <class ExecSpace, class Kernel>
void check_brute_force(const Kernel& w, double spacing) {
  std::mt19937 rng(31);
  for (const bool periodic : {false, true}) {
    const Geometry geo{Box{-0.2, 0.1, 0.8, 0.7}, periodic, periodic};
    SCOPED_TRACE(std::string(Kernel::name) + (periodic ? " periodic" : " bounded"));
    const Particles p = jittered_lattice(geo.box, spacing, rng);
    const auto reference = brute_force_density(w, p, geo);
    // Cells of the support, half, a third; square, and 4 times as many columns as rows (the
    // solver's shape); by the gather loop and by the symmetric sweep.
    for (const int rows : {1, 2, 3})
      for (const int columns : {rows, 4 * rows})
        for (const Loop loop : loops_on<ExecSpace>()) {
          SCOPED_TRACE(std::to_string(rows) + " rows and " + std::to_string(columns) +
                       " columns per support, " + (loop == Loop::gather ? "gather" : "symmetric"));
          const auto rho = cell_list_density<ExecSpace>(w, p, geo, rows, loop, columns);
          int failures = 0;
          double worst = 0;
          for (int i = 0; i < p.size(); ++i) {
            const double error = std::fabs(rho[i] - reference[i]) / reference[i];
            worst = std::max(worst, error);
            if (error > relative_tolerance && ++failures <= 10)
              ADD_FAILURE() << "particle " << i << ": " << rho[i] << " vs " << reference[i];
          }
          EXPECT_EQ(failures, 0) << "worst relative difference " << worst;
        }
  }
}

TYPED_TEST(SummationDensityTest, MatchesBruteForce) {
  const double spacing = 0.02;
  check_brute_force<TypeParam>(GaussianKernel(1.3 * spacing), spacing);
  check_brute_force<TypeParam>(CubicSplineKernel(1.3 * spacing), spacing);
  check_brute_force<TypeParam>(WendlandC2Kernel(1.3 * spacing), spacing);
}

// The pair loop visits neighbours in an order fixed by the cell list, so the sums are bitwise the
// same on every host backend and thread count, and run to run on a GPU
// (support/backends.hpp: BitwiseReference).
TYPED_TEST(SummationDensityTest, BitwiseTheSameAsOnSerial) {
  using Reference = capsph::testing::BitwiseReference<TypeParam>;
  std::mt19937 rng(37);
  const double spacing = 0.02;
  const GaussianKernel w(1.3 * spacing);
  for (const bool periodic : {false, true}) {
    const Geometry geo{Box{0.0, 0.0, 1.0, 1.0}, periodic, false};
    const Particles p = jittered_lattice(geo.box, spacing, rng);
    EXPECT_EQ(cell_list_density<TypeParam>(w, p, geo), cell_list_density<Reference>(w, p, geo));
    if constexpr (capsph::testing::runs_on_host<TypeParam>) {
      EXPECT_EQ(cell_list_density<TypeParam>(w, p, geo, 2, Loop::symmetric, 8),
                cell_list_density<Reference>(w, p, geo, 2, Loop::symmetric, 8));
    }
  }
}

// On a lattice of spacing L0 with m = rho0 L0^2, a particle whose support lies inside the lattice
// has rho = rho0 sum_m L0^2 W(|m| L0) over the integer offsets m. L0 is a power of two and the
// sites are at (k + 1/2) L0, so every separation is exactly |m| L0 and only the order of the sum
// and the product rho0 L0^2 round differently: 1e-13 as in the header.
template <class ExecSpace, class Kernel>
void check_lattice(const Kernel& w, double spacing, int side, double rho0, bool periodic,
                   double sum_bound) {
  SCOPED_TRACE(std::string(Kernel::name) + (periodic ? " periodic" : " bounded"));
  const double length = side * spacing;
  const Geometry geo{Box{0.0, 0.0, length, length}, periodic, periodic};
  Particles p;
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c) {
      p.x.push_back((c + 0.5) * spacing);
      p.y.push_back((r + 0.5) * spacing);
      p.mass.push_back(rho0 * spacing * spacing);
    }
  // The lattice kernel sum, accumulated on the host in its own order.
  const int reach = static_cast<int>(std::ceil(w.support() / spacing));
  double lattice_sum = 0;
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b) {
      const double rx = a * spacing, ry = b * spacing, r2 = rx * rx + ry * ry;
      if (r2 < w.support() * w.support()) lattice_sum += spacing * spacing * w.value(std::sqrt(r2));
    }
  for (const Loop loop : loops_on<ExecSpace>()) {
    SCOPED_TRACE(loop == Loop::gather ? "gather" : "symmetric");
    const auto rho = cell_list_density<ExecSpace>(w, p, geo, 2, loop, 8);
    int interior = 0, failures = 0;
    for (int k = 0; k < p.size(); ++k) {
      const double margin = std::min({p.x[k], p.y[k], length - p.x[k], length - p.y[k]});
      if (!periodic && margin <= w.support()) continue;
      ++interior;
      const double expected = rho0 * lattice_sum;
      if (std::fabs(rho[k] - expected) > relative_tolerance * expected && ++failures <= 10)
        ADD_FAILURE() << "particle " << k << ": " << rho[k] << " vs " << expected;
    }
    EXPECT_EQ(failures, 0);
    EXPECT_GT(interior, side * side / 2);
  }
  // Sanity: the lattice sum is 1 within the Poisson-summation bound of tests/smoothing
  // (truncation loss plus aliasing; at h = 1.3 L0: 3.9e-4 Gaussian, 1.2e-3 cubic spline,
  // 1.05e-2 Wendland C2).
  EXPECT_NEAR(lattice_sum, 1.0, sum_bound);
}

TYPED_TEST(SummationDensityTest, LatticeInteriorEqualsLatticeKernelSum) {
  const double spacing = 1.0 / 64, rho0 = 1000;
  for (const bool periodic : {false, true}) {
    check_lattice<TypeParam>(GaussianKernel(1.3 * spacing), spacing, 48, rho0, periodic, 4e-4);
    check_lattice<TypeParam>(CubicSplineKernel(1.3 * spacing), spacing, 48, rho0, periodic, 1.3e-3);
    check_lattice<TypeParam>(WendlandC2Kernel(1.3 * spacing), spacing, 48, rho0, periodic, 1.1e-2);
  }
}

}  // namespace
