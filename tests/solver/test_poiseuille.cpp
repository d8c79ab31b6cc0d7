// Start-up Poiseuille flow between plates (Morris, Fox & Zhu 1997; docs/method.md section 8):
// plates at y = 0 and y = L, periodic in x, body force F along x, fluid at rest at t = 0:
//   u(y,t) = F/(2 nu) y (L - y)
//            - sum_n 4 F L^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y / L) exp(-(2n+1)^2 pi^2 nu t /
//            L^2)
// The tolerance, 2 % of the steady centre-line speed u_max = F L^2 / (8 nu), is the issue's;
// Morris reports errors below 1 % at this resolution.
#include "scene/particle_builder.hpp"
#include "scene/scene_reader.hpp"
#include "solver/simulation.hpp"
#include "support/backends.hpp"
#include "support/case_files.hpp"

#include <cmath>

namespace {

using namespace capsph;
constexpr double pi = 3.14159265358979323846;

double series_velocity(double y, double t, double L, double F, double nu) {
  double u = F / (2 * nu) * y * (L - y);
  for (int n = 0; n < 200; ++n) {
    const double k = 2 * n + 1;
    u -= 4 * F * L * L / (nu * pi * pi * pi * k * k * k) * std::sin(k * pi * y / L) *
         std::exp(-k * k * pi * pi * nu * t / (L * L));
  }
  return u;
}

template <class ExecSpace>
class PoiseuilleTest : public ::testing::Test {};
TYPED_TEST_SUITE(PoiseuilleTest, capsph::testing::Backends, capsph::testing::BackendName);

TYPED_TEST(PoiseuilleTest, MatchesSeriesSolutionAtTwoTimes) {
  Scene scene = read_scene(capsph::testing::case_path("poiseuille.toml"), {});
  auto initial = build_particles(scene);
  // Geometry from the fluid particles: plates half a spacing outside the outer fluid rows.
  double ymin = 1e300, ymax = -1e300;
  for (std::size_t i = 0; i < initial.size(); ++i)
    if (initial.kind(i) == static_cast<int>(ParticleKind::fluid)) {
      ymin = std::fmin(ymin, initial.y(i));
      ymax = std::fmax(ymax, initial.y(i));
    }
  const double y0 = ymin - 0.5 * scene.spacing, L = ymax - ymin + scene.spacing;
  const double F = scene.gravity[0];
  const double nu = scene.materials.at(0).viscosity / scene.materials.at(0).density;
  const double umax = F * L * L / (8 * nu);

  Simulation<TypeParam> sim(scene, initial);
  for (double t_check : {0.1, 1.0}) {
    while (sim.time() < t_check - 0.5 * sim.dt()) sim.step();
    auto s = sim.host_state();
    double worst = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.kind(i) != static_cast<int>(ParticleKind::fluid)) continue;
      const double exact = series_velocity(s.y(i) - y0, sim.time(), L, F, nu);
      worst = std::fmax(worst, std::fabs(s.vx(i) - exact));
    }
    std::printf("Poiseuille t = %.3f s: max |u - u_series| / u_max = %.4f\n", sim.time(),
                worst / umax);
    EXPECT_LT(worst / umax, 0.02) << "t = " << sim.time();
  }
}

}  // namespace
