// The interfacial drag's time-step limit (core/time_step.hpp, docs/walls.md): dt <= 0.5 / k with
// k = 2 eta* N / m the largest drag rate on a liquid particle, N the smooth form's contact count
// N_c or, per pair, the bound pi (L0^S / L0 + 1/sqrt(2))^2 on the partners within L0^S; the
// limit binds when eta* is large enough. Computed from the scene the Simulation runs; compared
// to 1e-12 relative (a few roundings of the same formula).
#include "scene/particle_builder.hpp"
#include "scene/scene_reader.hpp"
#include "solver/simulation.hpp"
#include "walls/smooth_interfacial_viscosity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using namespace capsph;

const std::string scene_with(const std::string& form, double eta) {
  return R"(
[domain]
min = [-0.5e-3, -0.5e-3]
max = [1.5e-3, 1.5e-3]
[discretisation]
spacing = 5e-5
[time]
end = 1e-3
[[material]]
name = "liquid"
density = 1000
sound_speed = 10
[[material]]
name = "solid"
density = 1000
sound_speed = 10
[[block]]
name = "drop"
material = "liquid"
min = [0, 0]
max = [1e-3, 5e-4]
[[block]]
name = "floor"
kind = "solid"
material = "solid"
min = [0, -3e-4]
max = [1e-3, 0]
[interfacial_viscosity]
form = ")" +
         form + R"("
eta = )" +
         std::to_string(eta) + R"(
cutoff = 1e-4
)";
}

double interfacial_limit(const std::string& form, double eta) {
  const Scene scene = parse_scene(scene_with(form, eta), "interfacial.toml");
  const Simulation<Kokkos::DefaultHostExecutionSpace> sim(scene, build_particles(scene));
  return sim.limits().term;
}

TEST(InterfacialTimeStep, HalfTheInverseDragRate) {
  const double L0 = 5e-5, mass = 1000 * L0 * L0, eta = 0.002;
  const double n_smooth = interfacial_contact(2.0).count;
  const double n_pair = 3.14159265358979323846 * std::pow(2.0 + 0.7071067811865476, 2);
  EXPECT_NEAR(interfacial_limit("smooth", eta), 0.5 * mass / (2 * eta * n_smooth),
              1e-12 * 0.5 * mass / (2 * eta * n_smooth));
  EXPECT_NEAR(interfacial_limit("per_pair", eta), 0.5 * mass / (2 * eta * n_pair),
              1e-12 * 0.5 * mass / (2 * eta * n_pair));
}

TEST(InterfacialTimeStep, BindsWhenTheDragIsStrong) {
  const Scene scene = parse_scene(scene_with("smooth", 50.0), "interfacial.toml");
  const Simulation<Kokkos::DefaultHostExecutionSpace> sim(scene, build_particles(scene));
  EXPECT_EQ(sim.limits().smallest(), sim.limits().term);
  EXPECT_EQ(sim.limits().binding(),
            "interfacial drag of [interfacial_viscosity] (0.5 m/(2 eta* N))");
  EXPECT_LE(sim.dt(), sim.limits().term);
}

}  // namespace
