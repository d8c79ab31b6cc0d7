// Conservation and reversibility of the integrator on an isolated fluid drop
// (cases/drop_no_tension.toml: no walls, no gravity, uniform initial velocity).
#include "scene/particle_builder.hpp"
#include "scene/scene_reader.hpp"
#include "solver/diagnostics.hpp"
#include "solver/simulation.hpp"
#include "support/backends.hpp"
#include "support/case_files.hpp"

#include <cmath>
#include <map>

namespace {

using namespace capsph;

template <class ExecSpace>
class ConservationTest : public ::testing::Test {};

// v -> -v for every particle (a functor: a test body cannot hold a device lambda).
template <class MemorySpace>
struct NegateVelocities {
  Kokkos::View<Real*, MemorySpace> vx, vy;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    vx(i) = -vx(i);
    vy(i) = -vy(i);
  }
};
TYPED_TEST_SUITE(ConservationTest, capsph::testing::Backends, capsph::testing::BackendName);

// Total linear momentum: every pair force is antisymmetric bit for bit, so only the summation
// of the per-particle accelerations (in a different order for each particle) rounds. Each step
// changes the momentum by ~ N eps |m a dt|; over 1000 steps that is ~1e-13 of sum m|v|, so
// 1e-10 relative (the bound) has three orders of headroom and still fails on any
// asymmetric term (which shows up at 1e-6 or worse).
TYPED_TEST(ConservationTest, LinearMomentumOver1000Steps) {
  Scene scene = read_scene(capsph::testing::case_path("drop_no_tension.toml"),
                           {"physics.artificial_viscosity.alpha=0.1"});
  auto initial = build_particles(scene);
  // A non-uniform velocity field (translation plus shear and rotation) so that the pressure
  // and viscous pair forces are far from zero and their antisymmetry is what is tested.
  for (std::size_t i = 0; i < initial.size(); ++i) {
    initial.vx(i) = 0.1 + 0.5 * initial.y(i) + 0.02 * std::sin(40 * initial.x(i));
    initial.vy(i) = -0.3 * initial.x(i) + 0.02 * std::cos(30 * initial.y(i));
  }
  Simulation<TypeParam> sim(scene, initial);
  const auto d0 = fluid_diagnostics(sim.host_state(), scene.materials);
  ASSERT_GT(d0.momentum_scale, 0);
  for (int k = 0; k < 1000; ++k) sim.step();
  const auto d1 = fluid_diagnostics(sim.host_state(), scene.materials);
  const double px = (d1.momentum_x - d0.momentum_x) / d0.momentum_scale;
  const double py = (d1.momentum_y - d0.momentum_y) / d0.momentum_scale;
  std::printf("momentum drift over 1000 steps: %.3e, %.3e (relative)\n", px, py);
  EXPECT_LT(std::fabs(px), 1e-10);
  EXPECT_LT(std::fabs(py), 1e-10);
  EXPECT_DOUBLE_EQ(d1.mass, d0.mass);
}

// Kick-drift-kick is time-reversible: run forward, negate the velocities, run back the same
// number of fixed steps, and every particle returns to its start. Without viscosity the forces
// depend on positions only; what remains is round-off amplified by the (mildly chaotic) flow.
// Measured ~1e-15 m on 1e-2 m particle spacing; the bound 1e-9 L0 leaves a wide margin but fails
// on any dissipative or velocity-dependent term (those leave errors of order 1e-4 L0).
TYPED_TEST(ConservationTest, LeapfrogIsReversible) {
  Scene scene = read_scene(capsph::testing::case_path("drop_no_tension.toml"), {});
  scene.artificial_alpha = scene.artificial_beta = 0;
  scene.laminar_viscosity = false;
  auto initial = build_particles(scene);
  Simulation<TypeParam> probe(scene, initial);
  scene.dt = probe.dt();  // fixed step: the adaptive one depends on the forces
  Simulation<TypeParam> sim(scene, initial);
  const int steps = 200;
  for (int k = 0; k < steps; ++k) sim.step();
  auto& s = sim.state();
  Kokkos::parallel_for(Kokkos::RangePolicy<TypeParam>(0, s.size()),
                       NegateVelocities<typename TypeParam::memory_space>{s.vx, s.vy});
  for (int k = 0; k < steps; ++k) sim.step();
  auto back = sim.host_state();
  std::map<int, std::pair<double, double>> start;
  for (std::size_t i = 0; i < initial.size(); ++i)
    start[initial.id(i)] = {initial.x(i), initial.y(i)};
  double worst = 0;
  for (std::size_t i = 0; i < back.size(); ++i) {
    const auto& p = start.at(back.id(i));
    worst = std::fmax(worst, std::hypot(back.x(i) - p.first, back.y(i) - p.second));
  }
  std::printf("reversibility: worst return error %.3e m (L0 = %.3e m)\n", worst, scene.spacing);
  EXPECT_LT(worst, 1e-9 * scene.spacing);
}

}  // namespace
