// Sums in an order fixed by the cell list (no atomics in any sum) and a cell list ordered
// independently of thread timing make runs bitwise identical on every host backend and thread
// count. ctest runs this binary on OpenMP with 1 and with 2 threads; each run is compared with
// Serial, so Serial == OpenMP(1) == OpenMP(2) bit for bit. On a GPU (ctest's .cuda entry) a run
// is compared with a second GPU run: bitwise reproducible run to run, not equal to Serial's bits
// (support/backends.hpp: BitwiseReference; docs/cuda.md).
#include "scene/particle_builder.hpp"
#include "scene/scene_reader.hpp"
#include "solver/simulation.hpp"
#include "support/backends.hpp"
#include "support/case_files.hpp"

#include <cmath>
#include <cstring>
#include <string>

namespace {

using namespace capsph;

template <class ExecSpace>
class DeterminismTest : public ::testing::Test {};
TYPED_TEST_SUITE(DeterminismTest, capsph::testing::Backends, capsph::testing::BackendName);

template <class ExecSpace>
ParticleState<Kokkos::HostSpace> run_dam_break(int steps, const char* precision = "double") {
  // A coarse dam break: splashing flow with walls, adaptive dt and periodic reordering.
  Scene scene =
      read_scene(capsph::testing::case_path("dam_break.toml"),
                 {"discretisation.spacing=0.05", "domain.min=[-0.2, -0.2]", "domain.max=[4.2, 5.0]",
                  std::string("discretisation.precision=\"") + precision + "\""});
  Simulation<ExecSpace> sim(scene, build_particles(scene));
  for (int k = 0; k < steps; ++k) sim.step();
  ParticleState<Kokkos::HostSpace> copy;
  deep_copy_state(copy, sim.host_state());
  return copy;
}

template <class ExecSpace>
void expect_bitwise_identical_to_serial(const char* precision) {
  const int steps = 150;
  const auto reference =
      run_dam_break<capsph::testing::BitwiseReference<ExecSpace>>(steps, precision);
  const auto result = run_dam_break<ExecSpace>(steps, precision);
  ASSERT_EQ(result.size(), reference.size());
  std::size_t mismatches = 0;
  visit_fields(
      [&](const char* name, const auto& a, const auto& b) {
        for (std::size_t i = 0; i < a.extent(0); ++i)
          if (std::memcmp(&a(i), &b(i), sizeof(a(i))) != 0) {
            if (mismatches++ < 5) ADD_FAILURE() << name << "[" << i << "] differs";
          }
      },
      result, reference);
  EXPECT_EQ(mismatches, 0u);
  // The run must have moved: a frozen state would compare equal trivially.
  double moved = 0;
  for (std::size_t i = 0; i < result.size(); ++i) moved += std::fabs(result.vy(i));
  EXPECT_GT(moved, 0);
}

TYPED_TEST(DeterminismTest, BitwiseIdenticalToSerial) {
  expect_bitwise_identical_to_serial<TypeParam>("double");
}
// The float pair sums keep the same fixed lane order, so mixed and float are as deterministic.
TYPED_TEST(DeterminismTest, MixedBitwiseIdenticalToSerial) {
  expect_bitwise_identical_to_serial<TypeParam>("mixed");
}
TYPED_TEST(DeterminismTest, FloatBitwiseIdenticalToSerial) {
  expect_bitwise_identical_to_serial<TypeParam>("float");
}

}  // namespace
