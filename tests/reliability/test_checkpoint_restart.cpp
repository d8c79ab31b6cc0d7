// Checkpoint and restart (docs/reliability.md): a run interrupted at step k and continued from
// its checkpoint ends in the same state, bit for bit and in the same order, as the run that was
// never interrupted; the checkpoint file returns every value it was given; a restart with
// another scene is refused. Each test runs on Serial and on OpenMP with 1 and 2 threads, and
// the restarted half may run on another backend than the first half.
#include "reliability/reliability_support.hpp"
#include "scene/particle_builder.hpp"
#include "solver/checkpoint.hpp"
#include "solver/simulation.hpp"
#include "support/backends.hpp"

#include <cmath>
#include <cstdio>

namespace {

using namespace capsph;
using namespace capsph::testing;
namespace fs = std::filesystem;
using HostState = ParticleState<Kokkos::HostSpace>;

template <class ExecSpace>
class CheckpointRestartTest : public ::testing::Test {};
TYPED_TEST_SUITE(CheckpointRestartTest, capsph::testing::Backends, capsph::testing::BackendName);

struct Finished {
  HostState state;
  RestartPoint clock;
};

template <class ExecSpace>
Finished finish(Simulation<ExecSpace>& sim, long until_step) {
  while (sim.steps() < until_step) sim.step();
  Finished f;
  deep_copy_state(f.state, sim.host_state());
  f.clock = sim.restart_point();
  return f;
}

// n steps without interruption against k steps, a checkpoint file, and n - k steps from it.
// k = 37, 40 and 43: any step (the particles are reordered at every step). The uninterrupted
// run is checked against Serial too (the restarted halves then equal Serial); on a GPU against a
// second GPU run (support/backends.hpp: BitwiseReference).
TYPED_TEST(CheckpointRestartTest, RestartedRunIsBitwiseTheUninterruptedOne) {
  const Scene scene = small_dam_break();
  const long n = 80;
  const std::vector<long> ks{37, 40, 43};
  TempDir dir;
  auto path_for = [&dir](long k) {
    return dir.path() / ("checkpoint_" + std::to_string(k) + ".h5");
  };

  // One uninterrupted run that leaves a checkpoint file at every k on its way.
  Simulation<TypeParam> uninterrupted(scene, build_particles(scene));
  for (const long k : ks) {
    while (uninterrupted.steps() < k) uninterrupted.step();
    Checkpoint c;
    c.state = uninterrupted.host_state();
    c.solver = uninterrupted.restart_point();
    c.scene = checkpoint_scene(scene);
    write_checkpoint(path_for(k), c, RunInfo{});
  }
  const Finished reference = finish(uninterrupted, n);
  {
    Simulation<BitwiseReference<TypeParam>> serial(scene, build_particles(scene));
    EXPECT_EQ(count_bitwise_differences(finish(serial, n).state, reference.state), 0u);
  }

  for (const long k : ks) {
    SCOPED_TRACE("checkpoint at step " + std::to_string(k));
    const Checkpoint back = read_checkpoint(path_for(k));
    ASSERT_EQ(back.solver.steps, k);
    Simulation<TypeParam> second(scene, back.state, back.solver);
    EXPECT_EQ(second.steps(), k);
    const Finished restarted = finish(second, n);

    EXPECT_EQ(count_bitwise_differences(restarted.state, reference.state), 0u);
    EXPECT_TRUE(same_bits(restarted.clock.time, reference.clock.time));
    EXPECT_TRUE(same_bits(restarted.clock.dt, reference.clock.dt));
    EXPECT_EQ(restarted.clock.steps, n);
    EXPECT_EQ(restarted.clock.warnings, reference.clock.warnings);
  }
  // The run must have moved: a frozen state would compare equal trivially.
  double speed = 0;
  for (std::size_t i = 0; i < reference.state.size(); ++i)
    speed += std::fabs(reference.state.vy(i));
  EXPECT_GT(speed, 0);
}

// The restart constructor neither reorders nor evaluates forces (either would change the bits
// of the continued run): it holds the given state as it is, with the given clock.
TYPED_TEST(CheckpointRestartTest, RestartKeepsTheStoredOrderAndAccelerations) {
  const Scene scene = small_dam_break();
  Simulation<TypeParam> first(scene, build_particles(scene));
  for (int k = 0; k < 25; ++k) first.step();  // 5 steps after the last reorder
  HostState stored;
  deep_copy_state(stored, first.host_state());
  Simulation<TypeParam> again(scene, stored, first.restart_point());
  HostState kept;
  deep_copy_state(kept, again.host_state());
  EXPECT_EQ(count_bitwise_differences(kept, stored), 0u);
  EXPECT_TRUE(same_bits(again.dt(), first.dt()));
  EXPECT_TRUE(same_bits(again.time(), first.time()));
  EXPECT_TRUE(same_bits(again.max_acceleration(), first.max_acceleration()));
}

TYPED_TEST(CheckpointRestartTest, FileReturnsEveryValueBitForBit) {
  const Scene scene = small_dam_break();
  Simulation<TypeParam> sim(scene, build_particles(scene));
  for (int k = 0; k < 12; ++k) sim.step();

  Checkpoint c;
  c.state = sim.host_state();
  c.solver = sim.restart_point();
  c.solver.warned_fixed_dt = true;
  c.solver.warnings = {"first \"warning\"\nwith a newline", "", "third"};
  c.scene = checkpoint_scene(scene);
  c.output.next_snapshot = 0.1 + 0.2;  // not a short decimal: must come back exactly
  c.output.next_row = std::nextafter(0.003, 1.0);
  c.output.next_checkpoint = 1e300;
  c.output.last_snapshot_step = 11;
  c.output.last_row_step = -1;
  c.output.snapshots = {{0.0, 0, 1418}, {0.02, 7, 1418}};
  c.output.series_columns = {"time", "step", "dt"};
  c.output.series_rows = {0, 0, 1e-4, 1e-4 / 3, 1, 1e-4};
  c.output.wall_time = 12.5;
  TempDir dir;
  const fs::path path = dir.path() / "checkpoint.h5";
  write_checkpoint(path, c, RunInfo{});
  EXPECT_TRUE(temporary_files(dir.path()).empty());

  const Checkpoint back = read_checkpoint(path);
  EXPECT_EQ(count_bitwise_differences(back.state, HostState(c.state)), 0u);
  EXPECT_TRUE(same_bits(back.solver.time, c.solver.time));
  EXPECT_TRUE(same_bits(back.solver.dt, c.solver.dt));
  EXPECT_EQ(back.solver.steps, 12);
  EXPECT_TRUE(back.solver.warned_fixed_dt);
  EXPECT_EQ(back.solver.warnings, c.solver.warnings);
  EXPECT_EQ(back.scene.file, scene.file);
  EXPECT_EQ(back.scene.text, scene.text);
  EXPECT_EQ(back.scene.overrides, scene.overrides);
  EXPECT_EQ(back.scene.parameters, c.scene.parameters);
  EXPECT_EQ(back.scene.resolved, c.scene.resolved);
  EXPECT_TRUE(same_bits(back.output.next_snapshot, c.output.next_snapshot));
  EXPECT_TRUE(same_bits(back.output.next_row, c.output.next_row));
  EXPECT_TRUE(same_bits(back.output.next_checkpoint, c.output.next_checkpoint));
  EXPECT_EQ(back.output.last_snapshot_step, 11);
  EXPECT_EQ(back.output.last_row_step, -1);
  ASSERT_EQ(back.output.snapshots.size(), 2u);
  EXPECT_EQ(back.output.snapshots[1].step, 7);
  EXPECT_TRUE(same_bits(back.output.snapshots[1].time, 0.02));
  EXPECT_EQ(back.output.series_columns, c.output.series_columns);
  ASSERT_EQ(back.output.series_rows.size(), c.output.series_rows.size());
  for (std::size_t k = 0; k < c.output.series_rows.size(); ++k)
    EXPECT_TRUE(same_bits(back.output.series_rows[k], c.output.series_rows[k])) << k;
  EXPECT_TRUE(same_bits(back.output.wall_time, 12.5));
}

TYPED_TEST(CheckpointRestartTest, RefusesAnotherSceneAndBadFiles) {
  const Scene scene = small_dam_break();
  const CheckpointScene stored = checkpoint_scene(scene);
  // The same parameters reached another way (a value in the file given again by --set) pass.
  EXPECT_NO_THROW(require_same_scene(stored, small_dam_break({"time.end=1.0"}), "c.h5"));
  try {
    require_same_scene(stored, small_dam_break({"time.end=2.0"}), "DIR/checkpoint.h5");
    ADD_FAILURE() << "a scene with another end time was accepted";
  } catch (const CheckpointError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("DIR/checkpoint.h5"), std::string::npos) << what;
    EXPECT_NE(what.find("[time] end = 2.0"), std::string::npos) << what;
    EXPECT_NE(what.find("[time] end = 1.0"), std::string::npos) << what;
  }
  EXPECT_THROW(require_same_scene(stored, small_dam_break({"discretisation.spacing=0.06"}), "c"),
               CheckpointError);

  TempDir dir;
  EXPECT_THROW(read_checkpoint(dir.path() / "checkpoint.h5"), CheckpointError);  // missing
  {
    std::FILE* f = std::fopen((dir.path() / "garbage.h5").c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("not HDF5", f);
    std::fclose(f);
  }
  EXPECT_THROW(read_checkpoint(dir.path() / "garbage.h5"), CheckpointError);
}

}  // namespace
