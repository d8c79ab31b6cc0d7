// The extrapolated wall pressure (kernels/walls/extrapolated_wall_pressure.hpp, docs/walls.md):
// for a liquid of uniform density whose pressure is hydrostatic, p(y) = p0 - rho (g_y - a_y)...
// the extrapolation is exact. With p_f linear in position and rho_f = rho constant,
//   sum_f p_f W / sum_f W = p(x_bar)        (x_bar the kernel-weighted mean fluid position)
//   (g - a_w) . sum_f rho r_wf W / sum_f W = rho (g - a_w) . (x_w - x_bar),
// so p_w = p(x_w) whenever p's gradient is rho (g - a_w): the formula extends the hydrostatic
// field into the wall. Tolerance 1e-12 of the largest pressure: each sum rounds at most
// ~n eps relative (n ~ 30 fluid neighbours, eps 1.1e-16), and the division and the hydrostatic
// product add a few eps; 1e-12 leaves a margin of ~100.
#include "walls/extrapolated_wall_pressure.hpp"
#include "smoothing/gaussian.hpp"
#include "support/backends.hpp"

#include <cmath>
#include <vector>

namespace {

using namespace capsph;

constexpr double L0 = 1e-3, rho0 = 1000, g = 9.81, c = 20, depth = 0.03;

template <class ExecSpace>
class ExtrapolatedWallPressureTest : public ::testing::Test {};
TYPED_TEST_SUITE(ExtrapolatedWallPressureTest, capsph::testing::Backends,
                 capsph::testing::BackendName);

struct Result {
  std::vector<double> x, y, p, rho;
  std::vector<int> kind;
};

// A liquid block above a 4-layer floor, the liquid's pressure set to the hydrostatic field of
// gravity (0, -g) with the floor accelerating at (0, a) (the field then has gradient
// -rho (g + a) in y), and the floor's pressure extrapolated.
template <class ExecSpace>
Result extrapolate(double floor_acceleration) {
  using Space = typename ExecSpace::memory_space;
  const int nx = 20, fluid_rows = 15, floor_rows = 4;
  ParticleState<Kokkos::HostSpace> host(nx * (fluid_rows + floor_rows));
  int k = 0;
  for (int j = -floor_rows; j < fluid_rows; ++j)
    for (int i = 0; i < nx; ++i, ++k) {
      host.x(k) = (i + 0.5) * L0;
      host.y(k) = (j + 0.5) * L0;
      host.mass(k) = rho0 * L0 * L0;
      const bool fluid = j >= 0;
      host.kind(k) = static_cast<int>(fluid ? ParticleKind::fluid : ParticleKind::solid);
      host.material(k) = 0;
      host.group(k) = fluid ? -1 : 0;
      host.rho(k) = fluid ? rho0 : -1;
      host.p(k) = fluid ? rho0 * (g + floor_acceleration) * (depth - host.y(k)) : -1;
      host.id(k) = k;
    }
  ParticleState<Space> state;
  deep_copy_state(state, host);

  const GaussianKernel kernel(1.3 * L0);
  const CellGrid grid = make_cell_grid(Box{0, -6 * L0, nx * L0, (fluid_rows + 2) * L0},
                                       kernel.support(), true, false);
  CellList<ExecSpace> cells;
  cells.build_by_kind(grid, state);
  cells.reorder(state);  // fluid first, then the floor

  auto materials = Kokkos::View<MaterialParams*, Space>("materials", 1);
  auto mh = Kokkos::create_mirror_view(materials);
  mh(0) = make_material_params(rho0, c, 7, 0, 0);
  Kokkos::deep_copy(materials, mh);
  // The floor's group ramps its velocity up from t = 0 over 1 s: acceleration (0, a) at t = 0.5.
  auto motions = Kokkos::View<PrescribedMotion*, Space>("motions", 1);
  auto moh = Kokkos::create_mirror_view(motions);
  moh(0) = PrescribedMotion{0, floor_acceleration, 0, 1e300, 1};
  Kokkos::deep_copy(motions, moh);
  const int n = static_cast<int>(state.size()), n_fluid = nx * fluid_rows;
  gather_pairs<ExecSpace>("wall_pressure",
                          ExtrapolatedWallPressure<GaussianKernel, Space>{
                              kernel, materials, motions, state.material, state.group, state.x,
                              state.y, state.rho, state.p, 0, -g, 0.5, false},
                          cells.view(Segment::fluid), n_fluid, n, false);
  const auto out = create_host_copy(state);
  Result r;
  for (std::size_t i = 0; i < out.size(); ++i) {
    r.x.push_back(out.x(i));
    r.y.push_back(out.y(i));
    r.p.push_back(out.p(i));
    r.rho.push_back(out.rho(i));
    r.kind.push_back(out.kind(i));
  }
  return r;
}

template <class ExecSpace>
void expect_hydrostatic_extension(double floor_acceleration) {
  const Result r = extrapolate<ExecSpace>(floor_acceleration);
  const double p_scale = rho0 * (g + floor_acceleration) * (depth + 4 * L0);
  const MaterialParams m = make_material_params(rho0, c, 7, 0, 0);
  const double support = 3 * 1.3 * L0;
  int reached = 0, beyond = 0;
  for (std::size_t i = 0; i < r.p.size(); ++i) {
    if (r.kind[i] != static_cast<int>(ParticleKind::solid)) continue;
    // The first fluid row is at y = L0/2: a solid at depth d reaches it when d + L0/2 < support.
    if (-r.y[i] + 0.5 * L0 < support) {
      const double expected = rho0 * (g + floor_acceleration) * (depth - r.y[i]);
      EXPECT_NEAR(r.p[i], expected, 1e-12 * p_scale) << "solid at y = " << r.y[i];
      // rho from the EOS: the EOS of that rho gives the pressure back.
      EXPECT_NEAR(tait_pressure(m, r.rho[i]), r.p[i], 1e-9 * p_scale);
      ++reached;
    } else {  // no fluid in reach: background and rho0
      EXPECT_EQ(r.p[i], 0.0);
      EXPECT_DOUBLE_EQ(r.rho[i], rho0);
      ++beyond;
    }
  }
  EXPECT_EQ(reached, 3 * 20);  // the rows at y = -0.5, -1.5, -2.5 L0 see fluid (support 3.9 L0)
  EXPECT_EQ(beyond, 20);       // the row at -3.5 L0 is 4 L0 from the first fluid row
}

TYPED_TEST(ExtrapolatedWallPressureTest, ExtendsTheHydrostaticFieldIntoTheFloor) {
  expect_hydrostatic_extension<TypeParam>(0);
}

TYPED_TEST(ExtrapolatedWallPressureTest, AcceleratingFloorAddsItsAcceleration) {
  expect_hydrostatic_extension<TypeParam>(3.0);
}

}  // namespace
