// Once a run is under way a step allocates nothing: no View is created in the step loop (the
// neighbour arrays and the permutation scratch are allocated once and reused). Counted with
// Kokkos' tool interface, which sees every View allocation on every memory space.
#include "scene/particle_builder.hpp"
#include "scene/scene_reader.hpp"
#include "solver/simulation.hpp"
#include "support/backends.hpp"
#include "support/case_files.hpp"

#include <atomic>

namespace {

using namespace capsph;

std::atomic<long> allocations{0};
void count_allocation(const Kokkos_Profiling_SpaceHandle, const char*, const void*,
                      const uint64_t) {
  ++allocations;
}

template <class ExecSpace>
class NoAllocationTest : public ::testing::Test {};
TYPED_TEST_SUITE(NoAllocationTest, capsph::testing::Backends, capsph::testing::BackendName);

TYPED_TEST(NoAllocationTest, StepsAllocateNothing) {
  Scene scene = read_scene(
      capsph::testing::case_path("dam_break.toml"),
      {"discretisation.spacing=0.05", "domain.min=[-0.2, -0.2]", "domain.max=[4.2, 5.0]"});
  Simulation<TypeParam> sim(scene, build_particles(scene));
  for (int k = 0; k < 20; ++k) sim.step();  // warm up: buffers sized
  allocations = 0;
  Kokkos::Tools::Experimental::set_allocate_data_callback(count_allocation);
  for (int k = 0; k < 50; ++k) sim.step();  // a build and a reorder every step
  Kokkos::Tools::Experimental::set_allocate_data_callback(nullptr);
  EXPECT_EQ(allocations.load(), 0);
  // The counter itself works: an allocation is seen.
  Kokkos::Tools::Experimental::set_allocate_data_callback(count_allocation);
  { Kokkos::View<double*, typename TypeParam::memory_space> probe("probe", 10); }
  Kokkos::Tools::Experimental::set_allocate_data_callback(nullptr);
  EXPECT_EQ(allocations.load(), 1);
}

}  // namespace
