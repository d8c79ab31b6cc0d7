// Hydrostatic tank (cases/hydrostatic_tank.toml): after a damped settling phase the pressure
// away from the walls and the free surface is rho0 g (H - y) (docs/method.md section 8).
// Tolerance: 2 % (the issue's); the weak compressibility alone shifts the pressure by
// ~ g int (rho - rho0) dy, below 1 % here. H, the level where the pressure extrapolates to zero,
// is defined only to within a particle spacing at a particle surface (the top layer has a
// deficient density and no pressure), so it is fitted, and the fit must lie within one spacing
// of the height the column's mass fills at rest density.
#include "scene/particle_builder.hpp"
#include "scene/scene_reader.hpp"
#include "solver/simulation.hpp"
#include "support/backends.hpp"
#include "support/case_files.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace capsph;

template <class ExecSpace>
class HydrostaticTest : public ::testing::Test {};
TYPED_TEST_SUITE(HydrostaticTest, capsph::testing::Backends, capsph::testing::BackendName);

// `precision`: the scene's discretisation.precision (core/precision.hpp).
template <class ExecSpace>
void check_hydrostatic_pressure(const std::string& precision) {
  // The case at half its resolution (20 x 20 fluid particles) keeps the test to seconds.
  Scene scene =
      read_scene(capsph::testing::case_path("hydrostatic_tank.toml"),
                 {"discretisation.spacing=0.01", "domain.min=[-0.07, -0.07]",
                  "domain.max=[0.47, 0.6]", "discretisation.precision=\"" + precision + "\""});
  auto initial = build_particles(scene);
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (std::size_t i = 0; i < initial.size(); ++i)
    if (initial.kind(i) == static_cast<int>(ParticleKind::fluid)) {
      xmin = std::fmin(xmin, initial.x(i));
      xmax = std::fmax(xmax, initial.x(i));
      ymin = std::fmin(ymin, initial.y(i));
      ymax = std::fmax(ymax, initial.y(i));
    }
  const double L0 = scene.spacing, h = scene.smoothing_length();
  const double bottom = ymin - 0.5 * L0, filled = ymax + 0.5 * L0;
  const double g = -scene.gravity[1], rho0 = scene.materials.at(0).density;

  // The case's relaxation phase (0.3 s of damping) brings the column to rest; 0.1 s of free
  // evolution after it shows the state is an equilibrium.
  ASSERT_GT(scene.relax_time, 0);
  Simulation<ExecSpace> sim(scene, initial);
  while (sim.time() < scene.relax_time + 0.1) sim.step();
  auto s = sim.host_state();

  auto interior_x = [&](std::size_t i) {
    return s.kind(i) == static_cast<int>(ParticleKind::fluid) && s.x(i) > xmin + 3 * h &&
           s.x(i) < xmax - 3 * h;
  };
  // Horizontal averages in bands of 2 spacings, from 3h above the bottom wall up to where the
  // depth is 30 % of the column (closer to the surface the relative error of a small pressure
  // is dominated by the surface layer).
  std::vector<std::pair<double, double>> bands;  // (mean y, mean p)
  for (double y0 = bottom + 3 * h; filled - (y0 + 2 * L0) > 0.3 * (filled - bottom); y0 += 2 * L0) {
    double sum_p = 0, sum_y = 0;
    int n = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (interior_x(i) && s.y(i) >= y0 && s.y(i) < y0 + 2 * L0) {
        sum_p += s.p(i);
        sum_y += s.y(i);
        ++n;
      }
    ASSERT_GT(n, 0);
    bands.push_back({sum_y / n, sum_p / n});
  }
  ASSERT_GE(bands.size(), 5u);
  double H = 0;  // least squares for the one free parameter of p = rho0 g (H - y)
  for (const auto& [y, p] : bands) H += p / (rho0 * g) + y;
  H /= bands.size();
  EXPECT_NEAR(H, filled, L0);
  for (const auto& [y, p] : bands) {
    const double exact = rho0 * g * (H - y);
    std::printf(
        "hydrostatic (%s) band y = %.3f m: p = %.1f Pa, rho0 g (H - y) = %.1f Pa (%+.2f %%)\n",
        precision.c_str(), y, p, exact, 100 * (p - exact) / exact);
    EXPECT_LT(std::fabs(p - exact), 0.02 * exact) << "band at y = " << y;
  }
  std::printf("hydrostatic: fitted H = %.4f m (mass fills %.4f m), %zu bands, %ld steps\n", H,
              filled, bands.size(), sim.steps());
}

TYPED_TEST(HydrostaticTest, PressureMatchesRhoGDepth) {
  check_hydrostatic_pressure<TypeParam>("double");
}

// Mixed and float precision (pair sums in float; in float also the stored state) must meet the
// same analytic answer with the same tolerance: float's 6e-8 relative rounding of 0.3 m
// coordinates and of the pair terms is far below the 2 % the test allows. One backend: the
// precision, not the backend, is under test.
TEST(HydrostaticPrecision, MixedMatchesRhoGDepth) {
  check_hydrostatic_pressure<Kokkos::DefaultHostExecutionSpace>("mixed");
}
TEST(HydrostaticPrecision, FloatMatchesRhoGDepth) {
  check_hydrostatic_pressure<Kokkos::DefaultHostExecutionSpace>("float");
}

}  // namespace
