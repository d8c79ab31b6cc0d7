// Branching a run off another run's state (solver/start_from.hpp) and the contact-angle probes of
// the time series (solver/contact_angle_series.hpp), on a short capillary tube:
// cases/tube_quick.toml with its column, walls and domain shortened (720 particles) and the
// substrate set moving at 20 mm/s from 1.3e-4 s on.
#include "scene/particle_builder.hpp"
#include "scene/scene_reader.hpp"
#include "solver/contact_angle_series.hpp"
#include "solver/simulation.hpp"
#include "solver/start_from.hpp"
#include "support/backends.hpp"
#include "support/case_files.hpp"
#include "support/temp_dir.hpp"

#include <cmath>

namespace {

using namespace capsph;
using namespace capsph::testing;
using HostState = ParticleState<Kokkos::HostSpace>;

// s: the branch is taken here, before the motion starts (at the start itself the branch would see
// the substrate's new velocity in its first force evaluation, which the straight run sees a step
// later).
constexpr double t1 = 1e-4;

Scene short_tube(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> set{"domain.min=[-0.35e-3,-0.8e-3]",  "domain.max=[1.55e-3,1.2e-3]",
                               "wall.tube.min=[0.0,-0.6e-3]",    "wall.tube.max=[1.2e-3,1.0e-3]",
                               "block.column.max=[1.2e-3,4e-4]", "motion[0].velocity=[0.0,0.02]",
                               "motion[0].start=1.3e-4"};
  set.insert(set.end(), extra.begin(), extra.end());
  return read_scene(case_path("tube_quick.toml"), set);
}

template <class ExecSpace>
class StartFromTest : public ::testing::Test {};
TYPED_TEST_SUITE(StartFromTest, capsph::testing::Backends, capsph::testing::BackendName);

// A run branched at t1 from another run of the same scene, through a checkpoint file, is the
// uninterrupted run bit for bit: same order, same accelerations, same clock.
TYPED_TEST(StartFromTest, BranchIsTheUninterruptedRunBitForBit) {
  const Scene scene = short_tube();
  TempDir dir;
  Simulation<TypeParam> straight(scene, build_particles(scene));
  while (straight.time() < t1 * (1 - 1e-12)) {
    straight.limit_next_step(t1 - straight.time());
    straight.step();
  }
  Checkpoint c;
  c.state = straight.host_state();
  c.solver = straight.restart_point();
  c.scene = checkpoint_scene(scene);
  write_checkpoint(dir.path() / "checkpoint.h5", c, RunInfo{});
  const StartingPoint from = read_starting_point(dir.path(), scene);
  EXPECT_EQ(from.clock.time, straight.time());
  EXPECT_EQ(from.clock.steps, straight.steps());
  Simulation<TypeParam> branch(scene, from.state, from.clock);
  for (int k = 0; k < 60; ++k) {  // past the motion's start
    straight.step();
    branch.step();
  }
  ASSERT_GT(branch.time(), scene.motions[0].start);
  EXPECT_EQ(branch.time(), straight.time());
  const HostState a = straight.host_state(), b = branch.host_state();
  ASSERT_EQ(a.size(), b.size());
  long differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    differing += a.id(i) != b.id(i) || a.x(i) != b.x(i) || a.y(i) != b.y(i) || a.vx(i) != b.vx(i) ||
                 a.vy(i) != b.vy(i) || a.rho(i) != b.rho(i);
  EXPECT_EQ(differing, 0);
}

// The tube's initial column has a flat top meeting both walls at 90 degrees, and the scene is
// mirror-symmetric: both probes must read 90 within the method's 1 degree (its accuracy on
// synthetic menisci), and agree with each other to 1e-4 degrees (the mirrored fits differ only
// in the round-off of their grid points, measured 8e-6 degrees).
TYPED_TEST(StartFromTest, ProbesReadTheInitialRightAngle) {
  const Scene scene = short_tube();
  const auto columns = series_columns(scene);
  ASSERT_EQ(columns.size(), 7u + 8u + 3u);  // two contact-angle probes, one velocity profile
  EXPECT_EQ(columns[7], "theta_left");
  EXPECT_EQ(columns[14], "fit_points_right");
  EXPECT_EQ(columns[15], "u_wall_tube");
  const ContactAngleSeries probes(scene);
  std::vector<double> row;
  probes.append(build_particles(scene), row);
  ASSERT_EQ(row.size(), 11u);
  std::printf("initial angles: left %.4f right %.4f degrees\n", row[0], row[4]);
  EXPECT_GT(row[3], 0);
  EXPECT_GT(row[7], 0);
  EXPECT_NEAR(row[0], 90.0, 1.0);
  EXPECT_NEAR(row[0], row[4], 1e-4);
  EXPECT_NEAR(row[1], 0.0, 1e-12);     // the left triple line lies on the left wall, x = 0
  EXPECT_NEAR(row[5], 1.2e-3, 1e-12);  // the right one on x = 1.2 mm
  EXPECT_NEAR(row[2], 4e-4, 0.5 * scene.spacing);  // at the column's top
}

// A checkpoint of another set of particles is refused, naming the file.
TYPED_TEST(StartFromTest, OtherParticlesAreRefused) {
  TempDir dir;
  const Scene scene = short_tube();
  Checkpoint c;
  c.state = build_particles(scene);
  c.solver.dt = 1e-6;
  c.scene = checkpoint_scene(scene);
  write_checkpoint(dir.path() / "checkpoint.h5", c, RunInfo{});
  EXPECT_NO_THROW(read_starting_point(dir.path(), scene));
  const Scene taller = short_tube({"block.column.max=[1.2e-3,5e-4]"});
  try {
    read_starting_point(dir.path(), taller);
    FAIL() << "a checkpoint of another particle set was accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint.h5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("particles"), std::string::npos) << e.what();
  }
  const Scene heavier = short_tube({"material.liquid.density=1000.0"});
  EXPECT_THROW(read_starting_point(dir.path(), heavier), CheckpointError);
}

}  // namespace
