// The symmetric sweep of the fluid accelerations (kernels/forces/symmetric_fluid_forces.hpp)
// against the gather loop (kernels/forces/fluid_forces.hpp), which evaluates every pair from
// both sides: the same terms, summed in another order, for every viscosity policy, with and
// without solids in the sums, in bounded and periodic boxes, in double and in float pair sums.
//
// Tolerance. a_i sums ~50 pair terms t_ij; two summation orders differ by at most
// 2 (n - 1) eps sum_j |t_ij| ~ 1e-14 (n |t|) in double, and the periodic image x_j +- L rounds
// differently (~1e-16 of the box, a relative ~1e-14 change of a term). The configuration is
// random (jittered positions, random pressures and velocities), so max_i |a_i| is several |t|
// and n |t| < 50 max_i |a_i|: 1e-11 max|a| leaves a margin of ~20 over 5e-13. In float
// (eps 6e-8, separations rounded once in both loops) the same reasoning gives 3e-4 max|a|.
// A wrong sign, mass or wall factor in either share of a pair moves a_i by ~|t|, far above both.
#include "forces/symmetric_fluid_forces.hpp"
#include "density/summation_density.hpp"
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

struct Configuration {
  ParticleState<Host> state;
  Box box;
  bool periodic_x;
};

// A jittered fluid lattice over three rows of wall particles (with wall normals and depths, for
// the no-slip factor), random velocities and pressures of both signs, two materials.
Configuration make_configuration(const double spacing, const bool periodic_x, std::mt19937& rng) {
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), unit(-1, 1), scale(0.8, 1.2);
  Configuration c;
  c.box = Box{0, -3 * spacing, 40 * spacing, 20 * spacing};
  c.periodic_x = periodic_x;
  std::vector<double> x, y, depth;
  std::vector<int> kind;
  for (int row = -3; row < 18; ++row)
    for (int col = 0; col < 40; ++col) {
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

MaterialTable<Host> two_materials() {
  Kokkos::View<MaterialParams*, Host> m("materials", 2);
  m(0) = make_material_params(1000, 20, 7, 0, 1e-3);
  m(1) = make_material_params(1000, 30, 7, 0, 5e-3);
  return m;
}

template <class Viscosity>
Viscosity make_viscosity(const double h, const ParticleState<Host>& s) {
  if constexpr (std::is_same_v<Viscosity, ArtificialViscosity>)
    return {0.1, 0.2, h};
  else if constexpr (std::is_same_v<Viscosity, LaminarViscosity<Host>>)
    return {h, s.surface_nx, s.surface_ny, s.surface_depth};
  else if constexpr (std::is_same_v<Viscosity, ArtificialAndLaminarViscosity<Host>>)
    return {{0.1, 0.2, h}, {h, s.surface_nx, s.surface_ny, s.surface_depth}};
  else
    return {};
}

struct Accelerations {
  std::vector<double> ax, ay;  // by particle id
};

template <class ExecSpace, class Viscosity, class S>
Accelerations accelerations(const Configuration& c, const bool include_solids,
                            const bool symmetric) {
  using Space = typename ExecSpace::memory_space;
  const double spacing = c.box.xmax / 40, h = 1.3 * spacing;
  const GaussianKernel kernel(h);
  ParticleState<Space> s;
  deep_copy_state(s, c.state);
  // The solver's grid: rows of half the support, columns of a quarter.
  const CellGrid grid = make_cell_grid(c.box, kernel.support(), c.periodic_x, false,
                                       kernel.support() / columns_per_support,
                                       kernel.support() / cells_per_support);
  CellList<ExecSpace> list;
  EXPECT_EQ(list.build(grid, s).outside_count, 0);
  list.reorder(s);
  const auto partners = make_partner_data<ExecSpace>(two_materials(), s);
  if (symmetric) {
    compute_symmetric_fluid_forces<ExecSpace>(
        SymmetricFluidForces<GaussianKernel, Viscosity, Space, S>{{
            kernel, make_viscosity<Viscosity>(h, s), list.view(), partners, s.x, s.y, s.vx, s.vy,
            s.rho, s.p, s.mass, s.ax, s.ay, 0.5, -9.81, include_solids}},
        s.size());
  } else {
    Kokkos::parallel_for(Kokkos::RangePolicy<ExecSpace>(0, s.size()),
                         FluidForces<GaussianKernel, Viscosity, Space, S>{
                             kernel, make_viscosity<Viscosity>(h, s), list.view(), partners, s.x,
                             s.y, s.vx, s.vy, s.rho, s.p, s.mass, s.ax, s.ay, 0.5, -9.81,
                             include_solids});
  }
  const auto host = create_host_copy(s);  // fences
  Accelerations a{std::vector<double>(host.size()), std::vector<double>(host.size())};
  for (std::size_t k = 0; k < host.size(); ++k) {
    a.ax[host.id(k)] = host.ax(k);
    a.ay[host.id(k)] = host.ay(k);
  }
  return a;
}

template <class ExecSpace, class Viscosity, class S>
void check_against_gather(const char* name, const double relative_tolerance) {
  std::mt19937 rng(41);
  for (const bool periodic : {false, true})
    for (const bool include_solids : {false, true}) {
      SCOPED_TRACE(std::string(name) + (periodic ? ", periodic x" : ", bounded") +
                   (include_solids ? ", solids in the sums" : ", fluid only"));
      const Configuration c = make_configuration(1.0 / 64, periodic, rng);
      const Accelerations gather = accelerations<ExecSpace, Viscosity, S>(c, include_solids, false);
      const Accelerations sweep = accelerations<ExecSpace, Viscosity, S>(c, include_solids, true);
      double scale = 0;
      for (std::size_t k = 0; k < gather.ax.size(); ++k)
        scale = std::max({scale, std::fabs(gather.ax[k]), std::fabs(gather.ay[k])});
      ASSERT_GT(scale, 1.0);
      int failures = 0;
      double worst = 0;
      for (std::size_t k = 0; k < gather.ax.size(); ++k) {
        const double error =
            std::max(std::fabs(sweep.ax[k] - gather.ax[k]), std::fabs(sweep.ay[k] - gather.ay[k]));
        ASSERT_TRUE(std::isfinite(sweep.ax[k]) && std::isfinite(sweep.ay[k])) << "particle " << k;
        worst = std::max(worst, error);
        if (error > relative_tolerance * scale && ++failures <= 10)
          ADD_FAILURE() << "particle " << k << ": (" << sweep.ax[k] << ", " << sweep.ay[k]
                        << ") vs gather (" << gather.ax[k] << ", " << gather.ay[k] << ")";
      }
      EXPECT_EQ(failures, 0) << "worst difference " << worst / scale << " of max|a| " << scale;
    }
}

template <class ExecSpace>
class SymmetricFluidForcesTest : public ::testing::Test {};
// The sweep runs on CPU threads only (a GPU runs the gather loop).
TYPED_TEST_SUITE(SymmetricFluidForcesTest, capsph::testing::HostBackends,
                 capsph::testing::BackendName);

constexpr double double_tolerance = 1e-11, float_tolerance = 3e-4;  // see the header

TYPED_TEST(SymmetricFluidForcesTest, MatchesTheGatherLoopInDouble) {
  check_against_gather<TypeParam, NoViscosity, double>("pressure only", double_tolerance);
  check_against_gather<TypeParam, ArtificialViscosity, double>("artificial", double_tolerance);
  check_against_gather<TypeParam, LaminarViscosity<Kokkos::HostSpace>, double>("laminar",
                                                                              double_tolerance);
  check_against_gather<TypeParam, ArtificialAndLaminarViscosity<Kokkos::HostSpace>, double>(
      "artificial and laminar", double_tolerance);
}

TYPED_TEST(SymmetricFluidForcesTest, MatchesTheGatherLoopInFloat) {
  check_against_gather<TypeParam, ArtificialAndLaminarViscosity<Kokkos::HostSpace>, float>(
      "artificial and laminar, float", float_tolerance);
}

// Every particle receives its terms in an order fixed by the cell list (row_phases.hpp), so the
// sweep is bitwise the same on every backend and thread count.
TYPED_TEST(SymmetricFluidForcesTest, BitwiseTheSameAsOnSerial) {
  std::mt19937 rng(43);
  const Configuration c = make_configuration(1.0 / 64, true, rng);
  using Viscosity = ArtificialAndLaminarViscosity<Kokkos::HostSpace>;
  const Accelerations here = accelerations<TypeParam, Viscosity, double>(c, true, true);
  const Accelerations serial = accelerations<Kokkos::Serial, Viscosity, double>(c, true, true);
  EXPECT_EQ(here.ax, serial.ax);
  EXPECT_EQ(here.ay, serial.ay);
}

}  // namespace
