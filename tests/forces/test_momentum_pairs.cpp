// The momentum pair sums (kernels/forces/momentum_pairs.hpp) over the traversals of
// neighbours/pair_traversal.hpp, on a jittered fluid lattice over three rows of wall particles
// (with wall normals and depths for the Morris no-slip factor), random velocities and pressures
// of both signs, two materials, in bounded and periodic boxes:
//  - the fluid pairs by the symmetric sweep against the gather, every viscosity policy, in double
//    and in float pair sums;
//  - the gather of the fluid-fluid and fluid-wall pairs against an O(N^2) walk over every pair
//    (the same pair function: this checks which pairs the cell list finds, periodic images
//    included);
//  - free-slip walls exert no viscous stress, no-slip ones drag;
//  - the sweep is bitwise the same on every host backend and thread count (the gather on a GPU
//    run to run).
//
// Tolerance. a_i sums ~50 pair terms t_ij; two summation orders differ by at most
// 2 (n - 1) eps sum_j |t_ij| ~ 1e-14 (n |t|) in double, and the periodic image x_j +- L rounds
// differently (~1e-16 of the box, a relative ~1e-14 change of a term). The configuration is
// random, so max_i |a_i| is several |t| and n |t| < 50 max_i |a_i|: 1e-11 max|a| leaves a margin
// of ~20 over 5e-13. In float (eps 6e-8, separations rounded once in both loops) the same
// reasoning gives 3e-4 max|a|. A wrong sign, mass or wall factor in either share of a pair moves
// a_i by ~|t|, far above both.
#include "forces/momentum_pairs.hpp"
#include "smoothing/gaussian.hpp"
#include "support/backends.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace capsph;
using Host = Kokkos::HostSpace;

constexpr int columns = 40;

struct Configuration {
  ParticleState<Host> state;
  Box box;
  bool periodic_x;
  double spacing;
};

Configuration make_configuration(const double spacing, const bool periodic_x, std::mt19937& rng) {
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), unit(-1, 1), scale(0.8, 1.2);
  Configuration c;
  c.box = Box{0, -3 * spacing, columns * spacing, 20 * spacing};
  c.periodic_x = periodic_x;
  c.spacing = spacing;
  std::vector<double> x, y, depth;
  std::vector<int> kind;
  for (int row = -3; row < 18; ++row)
    for (int col = 0; col < columns; ++col) {
      const bool wall = row < 0;
      x.push_back((col + 0.5 + (wall ? 0 : jitter(rng))) * spacing);
      y.push_back((row + 0.5 + (wall ? 0 : jitter(rng))) * spacing);
      depth.push_back(wall ? (-row - 0.5) * spacing : 0);
      kind.push_back(static_cast<int>(wall ? ParticleKind::solid : ParticleKind::fluid));
    }
  c.state = ParticleState<Host>(x.size());
  ParticleState<Host>& s = c.state;
  for (std::size_t k = 0; k < x.size(); ++k) {
    s.x(k) = x[k];
    s.y(k) = y[k];
    s.vx(k) = kind[k] == 0 ? 0.1 * unit(rng) : 0.02;
    s.vy(k) = kind[k] == 0 ? 0.1 * unit(rng) : 0;
    s.rho(k) = 1000 * scale(rng);
    s.p(k) = 2000 * unit(rng);
    s.mass(k) = 1000 * spacing * spacing * scale(rng);
    s.surface_nx(k) = 0;
    s.surface_ny(k) = 1;
    s.surface_depth(k) = depth[k];
    s.material(k) = static_cast<int>(k % 2);
    s.kind(k) = kind[k];
    s.group(k) = -1;
    s.id(k) = static_cast<int>(k);
  }
  return c;
}

template <class Space>
Kokkos::View<MaterialParams*, Space> two_materials() {
  Kokkos::View<MaterialParams*, Space> m("materials", 2);
  auto h = Kokkos::create_mirror_view(m);
  h(0) = make_material_params(1000, 20, 7, 0, 1e-3);
  h(1) = make_material_params(1000, 30, 7, 0, 5e-3);
  Kokkos::deep_copy(m, h);
  return m;
}

template <class Viscosity, class Space>
Viscosity make_viscosity(const double h) {
  if constexpr (std::is_same_v<Viscosity, ArtificialViscosity>)
    return {0.1, 0.2, h};
  else if constexpr (std::is_same_v<Viscosity, LaminarViscosity>)
    return {h};
  else if constexpr (std::is_same_v<Viscosity, ArtificialAnd<LaminarViscosity>>)
    return {{0.1, 0.2, h}, {h}};
  else if constexpr (std::is_same_v<Viscosity, MorrisWallViscosity<Space>>)
    return {h, {}, {}, {}};
  else
    return {};
}

enum class Traversal { gather, sweep, brute_force };

struct Accelerations {
  std::vector<double> ax, ay;  // by particle id
};

// The accelerations of the fluid pairs (and, with WallViscosity not void, of each fluid
// particle's wall pairs), starting from zero, by one traversal.
template <class ExecSpace, class Viscosity, class S, class WallViscosity = void>
Accelerations accelerations(const Configuration& c, const Traversal how) {
  using Space = typename ExecSpace::memory_space;
  const double h = 1.3 * c.spacing;
  const GaussianKernel kernel(h);
  ParticleState<Space> s;
  deep_copy_state(s, c.state);
  // The solver's grid: rows of half the support, columns of a quarter.
  const CellGrid grid =
      make_cell_grid(c.box, kernel.support(), c.periodic_x, false,
                     kernel.support() / columns_per_support, kernel.support() / cells_per_support);
  CellList<ExecSpace> list;
  EXPECT_EQ(list.build_by_kind(grid, s).outside_count, 0);
  list.reorder(s);
  Kokkos::deep_copy(s.ax, 0.0);
  Kokkos::deep_copy(s.ay, 0.0);
  const int n = static_cast<int>(s.size()), n_fluid = 18 * columns;
  const auto partners = make_partner_data<ExecSpace>(two_materials<Space>(), s);
  Kokkos::View<Real*, Space> p_term("p_over_rho2", n);
  Kokkos::parallel_for(Kokkos::RangePolicy<ExecSpace>(0, n),
                       PressureTerm<Space>{s.p, s.rho, p_term});
  using Fluid = MomentumPairs<GaussianKernel, Viscosity, Space, S>;
  const Fluid fluid{{s.ax, s.ay}, kernel, make_viscosity<Viscosity, Space>(h),
                    partners,     s.x,    s.y,
                    s.vx,         s.vy,   s.rho,
                    p_term,       s.mass};
  if (how == Traversal::brute_force) {
    // Every pair, periodic images by the minimum image, in Real.
    const auto host = create_host_copy(s);
    const auto host_term = Kokkos::create_mirror_view_and_copy(Host(), p_term);
    Accelerations a{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
    const auto hp =
        make_partner_data<Kokkos::DefaultHostExecutionSpace>(two_materials<Host>(), host);
    // The term on the host copy, with a viscosity policy bound to the host's views.
    auto on_host = [&](const auto& viscosity) {
      using HostViscosity = std::decay_t<decltype(viscosity)>;
      return MomentumPairs<GaussianKernel, HostViscosity, Host, S>{
          {host.ax, host.ay}, kernel,    viscosity, hp, host.x, host.y, host.vx, host.vy,
          host.rho,           host_term, host.mass};
    };
    const auto hf = on_host(make_viscosity<Viscosity, Host>(h));
    auto walk = [&](const auto& term, int i, int j_begin, int j_end) {
      const auto own = term.own(i);
      const double cut2 = term.cutoff() * term.cutoff();
      for (int j = j_begin; j < j_end; ++j) {
        if (j == i) continue;
        double rx = host.x(i) - host.x(j), ry = host.y(i) - host.y(j);
        if (c.periodic_x) rx -= c.box.xmax * std::round(rx / c.box.xmax);
        const Separation<S> d{S(rx), S(ry), S(rx) * S(rx) + S(ry) * S(ry)};
        if (!(d.r2 < S(cut2))) continue;
        S to_i[2], to_j[2];
        term.pair(own, j, d, to_i, to_j);
        a.ax[host.id(i)] += to_i[0];
        a.ay[host.id(i)] += to_i[1];
      }
    };
    for (int i = 0; i < n_fluid; ++i) {
      walk(hf, i, 0, n_fluid);
      // The walk sums no-slip walls (the only wall policy with views to rebind to the host).
      if constexpr (std::is_same_v<WallViscosity, MorrisWallViscosity<Space>>) {
        walk(on_host(bind_to_state(MorrisWallViscosity<Host>{h, {}, {}, {}}, host)), i, n_fluid, n);
      }
    }
    return a;
  }
  bool swept = false;
  if constexpr (capsph::testing::runs_on_host<ExecSpace>) {
    if (how == Traversal::sweep) {
      sweep_pairs<ExecSpace>("fluid", fluid, list.view(Segment::fluid));
      swept = true;
    }
  }
  EXPECT_EQ(swept, how == Traversal::sweep) << "the symmetric sweep runs on CPU threads only";
  if (!swept) gather_pairs<ExecSpace>("fluid", fluid, list.view(Segment::fluid), 0, n_fluid, true);
  if constexpr (!std::is_void_v<WallViscosity>) {
    const MomentumPairs<GaussianKernel, WallViscosity, Space, S> wall{
        {s.ax, s.ay}, kernel, bind_to_state(make_viscosity<WallViscosity, Space>(h), s),
        partners,     s.x,    s.y,
        s.vx,         s.vy,   s.rho,
        p_term,       s.mass};
    gather_pairs<ExecSpace>("walls", wall, list.view(Segment::solid), 0, n_fluid, false);
  }
  const auto host = create_host_copy(s);  // fences
  Accelerations a{std::vector<double>(n), std::vector<double>(n)};
  for (int k = 0; k < n; ++k) {
    a.ax[host.id(k)] = host.ax(k);
    a.ay[host.id(k)] = host.ay(k);
  }
  return a;
}

void expect_close(const Accelerations& got, const Accelerations& want, const double tolerance) {
  double scale = 0;
  for (std::size_t k = 0; k < want.ax.size(); ++k)
    scale = std::max({scale, std::fabs(want.ax[k]), std::fabs(want.ay[k])});
  ASSERT_GT(scale, 1.0);
  int failures = 0;
  double worst = 0;
  for (std::size_t k = 0; k < want.ax.size(); ++k) {
    ASSERT_TRUE(std::isfinite(got.ax[k]) && std::isfinite(got.ay[k])) << "particle " << k;
    const double error =
        std::max(std::fabs(got.ax[k] - want.ax[k]), std::fabs(got.ay[k] - want.ay[k]));
    worst = std::max(worst, error);
    if (error > tolerance * scale && ++failures <= 10)
      ADD_FAILURE() << "particle " << k << ": (" << got.ax[k] << ", " << got.ay[k] << ") vs ("
                    << want.ax[k] << ", " << want.ay[k] << ")";
  }
  EXPECT_EQ(failures, 0) << "worst difference " << worst / scale << " of max|a| " << scale;
}

// The traversal of the fluid pairs a backend runs (kernels/forces/force_stage.hpp).
template <class ExecSpace>
constexpr Traversal fluid_traversal =
    capsph::testing::runs_on_host<ExecSpace> ? Traversal::sweep : Traversal::gather;

template <class ExecSpace>
class MomentumPairsTest : public ::testing::Test {};
TYPED_TEST_SUITE(MomentumPairsTest, capsph::testing::Backends, capsph::testing::BackendName);
// The symmetric sweep's tests: on CPU threads only.
template <class ExecSpace>
class MomentumSweepTest : public ::testing::Test {};
TYPED_TEST_SUITE(MomentumSweepTest, capsph::testing::HostBackends, capsph::testing::BackendName);

constexpr double double_tolerance = 1e-11, float_tolerance = 3e-4;  // see the header

template <class ExecSpace, class Viscosity, class S>
void sweep_matches_gather(const char* name, const double tolerance) {
  std::mt19937 rng(41);
  for (const bool periodic : {false, true}) {
    SCOPED_TRACE(std::string(name) + (periodic ? ", periodic x" : ", bounded"));
    const Configuration c = make_configuration(1.0 / 64, periodic, rng);
    expect_close(accelerations<ExecSpace, Viscosity, S>(c, Traversal::sweep),
                 accelerations<ExecSpace, Viscosity, S>(c, Traversal::gather), tolerance);
  }
}

TYPED_TEST(MomentumSweepTest, SweepMatchesGatherInDouble) {
  sweep_matches_gather<TypeParam, NoViscosity, double>("pressure only", double_tolerance);
  sweep_matches_gather<TypeParam, ArtificialViscosity, double>("artificial", double_tolerance);
  sweep_matches_gather<TypeParam, LaminarViscosity, double>("laminar", double_tolerance);
  sweep_matches_gather<TypeParam, ArtificialAnd<LaminarViscosity>, double>("artificial and laminar",
                                                                           double_tolerance);
}

TYPED_TEST(MomentumSweepTest, SweepMatchesGatherInFloat) {
  sweep_matches_gather<TypeParam, ArtificialAnd<LaminarViscosity>, float>(
      "artificial and laminar, float", float_tolerance);
}

// The cell list finds every pair within the cut-off, periodic images included, and no other:
// the gathers of fluid and no-slip wall pairs equal the walk over all pairs.
TYPED_TEST(MomentumPairsTest, GatherFindsEveryPair) {
  std::mt19937 rng(43);
  using Wall = MorrisWallViscosity<typename TypeParam::memory_space>;
  for (const bool periodic : {false, true}) {
    SCOPED_TRACE(periodic ? "periodic x" : "bounded");
    const Configuration c = make_configuration(1.0 / 64, periodic, rng);
    expect_close(
        accelerations<TypeParam, LaminarViscosity, double, Wall>(c, Traversal::gather),
        accelerations<TypeParam, LaminarViscosity, double, Wall>(c, Traversal::brute_force),
        double_tolerance);
  }
}

// A free-slip wall (docs/walls.md) exerts no viscous stress: with no pressure anywhere, the
// fluid's accelerations with the walls' pairs summed without a laminar term equal those without
// any wall pair, bit for bit (each wall pair adds an exact zero); the Morris no-slip wall drags.
TYPED_TEST(MomentumPairsTest, FreeSlipWallsExertNoViscousStress) {
  std::mt19937 rng(47);
  Configuration c = make_configuration(1.0 / 64, true, rng);
  for (std::size_t k = 0; k < c.state.size(); ++k) c.state.p(k) = 0;
  using Wall = MorrisWallViscosity<typename TypeParam::memory_space>;
  constexpr Traversal how = fluid_traversal<TypeParam>;
  const Accelerations no_walls = accelerations<TypeParam, LaminarViscosity, double>(c, how);
  const Accelerations free_slip =
      accelerations<TypeParam, LaminarViscosity, double, NoViscosity>(c, how);
  const Accelerations no_slip = accelerations<TypeParam, LaminarViscosity, double, Wall>(c, how);
  EXPECT_EQ(free_slip.ax, no_walls.ax);
  EXPECT_EQ(free_slip.ay, no_walls.ay);
  // The walls' drag: of the order of the fluid's own viscous accelerations (the walls move at
  // 0.02 m/s under fluid at +-0.1 m/s); a tenth of their largest is far above round-off.
  double drag = 0, laminar = 0;
  for (std::size_t k = 0; k < no_slip.ax.size(); ++k) {
    drag = std::max(drag, std::fabs(no_slip.ax[k] - free_slip.ax[k]));
    laminar = std::max(laminar, std::fabs(no_walls.ax[k]));
  }
  EXPECT_GT(laminar, 0.0);
  EXPECT_GT(drag, 0.1 * laminar);
}

// Every particle receives its terms in an order fixed by the cell list (row_phases.hpp), so the
// sweep is bitwise the same on every host backend and thread count, and the gather on a GPU run
// to run (support/backends.hpp: BitwiseReference).
TYPED_TEST(MomentumPairsTest, BitwiseTheSameAsOnSerial) {
  using Reference = capsph::testing::BitwiseReference<TypeParam>;
  std::mt19937 rng(53);
  const Configuration c = make_configuration(1.0 / 64, true, rng);
  using Viscosity = ArtificialAnd<LaminarViscosity>;
  constexpr Traversal how = fluid_traversal<TypeParam>;
  const Accelerations here = accelerations<TypeParam, Viscosity, double>(c, how);
  const Accelerations reference = accelerations<Reference, Viscosity, double>(c, how);
  EXPECT_EQ(here.ax, reference.ax);
  EXPECT_EQ(here.ay, reference.ay);
}

}  // namespace
