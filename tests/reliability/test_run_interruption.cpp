// The run driver stopped and continued (docs/reliability.md): a run stopped twice by a stop
// request and restarted from its checkpoint each time writes the same snapshots, rows and final
// state as a run never stopped; a run killed after a periodic checkpoint (its later files left
// behind) continues from that checkpoint to the same end; a diverging run keeps and names its
// last good snapshot and writes no checkpoint of the bad state.
#include "reliability/reliability_support.hpp"
#include "solver/checkpoint.hpp"
#include "solver/run_driver.hpp"
#include "support/backends.hpp"

#include <csignal>
#include <fstream>
#include <sstream>

namespace {

using namespace capsph;
using namespace capsph::testing;
namespace fs = std::filesystem;

template <class ExecSpace>
class RunInterruptionTest : public ::testing::Test {};
TYPED_TEST_SUITE(RunInterruptionTest, capsph::testing::Backends, capsph::testing::BackendName);

// About 155 steps, snapshots every 0.02 s, a row every 0.001 s.
Scene short_dam_break(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> overrides{"time.end=0.04"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return small_dam_break(overrides);
}

RunOptions options_for(const fs::path& dir, Backend backend) {
  RunOptions o;
  o.output_dir = dir.string();
  o.backend = backend;
  o.progress = false;
  return o;
}

// The backend the uninterrupted reference runs on: Serial, whose results the host backends
// equal bit for bit, or on a GPU the GPU itself (support/backends.hpp: BitwiseReference).
template <class ExecSpace>
Backend reference_backend() {
  return backend_of<BitwiseReference<ExecSpace>>();
}

// A host backend of this build other than `backend`, or `backend` if there is none (on a GPU:
// the GPU, whose last bits differ from the host's).
Backend other_backend_with_the_same_bits(const Backend backend) {
  if (backend == Backend::cuda) return backend;
  for (const Backend b : available_backends())
    if (b != backend && b != Backend::cuda) return b;
  return backend;
}

// A stop request on the n-th poll (the driver polls once before every step).
std::function<int()> stop_on_poll(int n, int signal_number) {
  auto polls = std::make_shared<int>(0);
  return [polls, n, signal_number] { return ++*polls == n ? signal_number : 0; };
}

// The data rows of series.csv (its comment lines name the command line and start time).
std::vector<std::string> series_rows(const fs::path& dir) {
  std::ifstream in(dir / "series.csv");
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') rows.push_back(line);
  return rows;
}

void expect_same_run(const fs::path& a, const fs::path& b) {
  const Checkpoint x = read_checkpoint(checkpoint_path(a));
  const Checkpoint y = read_checkpoint(checkpoint_path(b));
  EXPECT_EQ(count_bitwise_differences(y.state, x.state), 0u);
  EXPECT_EQ(y.solver.steps, x.solver.steps);
  EXPECT_TRUE(same_bits(y.solver.time, x.solver.time));
  EXPECT_TRUE(same_bits(y.solver.dt, x.solver.dt));
  ASSERT_EQ(y.output.series_rows.size(), x.output.series_rows.size());
  for (std::size_t k = 0; k < x.output.series_rows.size(); ++k)
    ASSERT_TRUE(same_bits(y.output.series_rows[k], x.output.series_rows[k])) << "value " << k;
  ASSERT_EQ(y.output.snapshots.size(), x.output.snapshots.size());
  for (std::size_t k = 0; k < x.output.snapshots.size(); ++k) {
    EXPECT_EQ(y.output.snapshots[k].step, x.output.snapshots[k].step);
    EXPECT_TRUE(same_bits(y.output.snapshots[k].time, x.output.snapshots[k].time));
  }
  EXPECT_EQ(series_rows(b), series_rows(a));
  EXPECT_TRUE(temporary_files(b).empty());
}

TYPED_TEST(RunInterruptionTest, StoppedTwiceAndRestartedEqualsUninterrupted) {
  const Scene scene = short_dam_break();
  const Backend backend = backend_of<TypeParam>();
  TempDir dir;
  const fs::path reference = dir.path() / "reference", stopped = dir.path() / "stopped";
  std::ostringstream log;
  const RunResult full =
      run_scene(scene, options_for(reference, reference_backend<TypeParam>()), log);
  ASSERT_EQ(full.end, RunEnd::completed) << full.summary.status;
  ASSERT_GT(full.summary.steps, 100);

  RunOptions first = options_for(stopped, backend);
  first.stop_signal = stop_on_poll(60, SIGTERM);
  const RunResult r1 = run_scene(scene, first, log);
  EXPECT_EQ(r1.end, RunEnd::interrupted);
  EXPECT_EQ(r1.signal, SIGTERM);
  EXPECT_EQ(r1.summary.steps, 59);
  EXPECT_NE(r1.summary.status.find("interrupted by SIGTERM after step 59"), std::string::npos)
      << r1.summary.status;
  EXPECT_EQ(r1.checkpoint, checkpoint_path(stopped));
  EXPECT_TRUE(temporary_files(stopped).empty());

  RunOptions second = options_for(stopped, backend);
  second.restart = true;
  second.stop_signal = stop_on_poll(33, SIGINT);
  const RunResult r2 = run_scene(scene, second, log);
  EXPECT_EQ(r2.end, RunEnd::interrupted);
  EXPECT_EQ(r2.signal, SIGINT);
  EXPECT_EQ(r2.summary.steps, 59 + 32);

  // The last part on another backend: restarts need not keep the backend.
  RunOptions third = options_for(stopped, other_backend_with_the_same_bits(backend));
  third.restart = true;
  const RunResult r3 = run_scene(scene, third, log);
  ASSERT_EQ(r3.end, RunEnd::completed) << r3.summary.status;
  EXPECT_EQ(r3.summary.steps, full.summary.steps);
  expect_same_run(reference, stopped);
}

TYPED_TEST(RunInterruptionTest, KilledAfterAPeriodicCheckpointContinuesFromIt) {
  const Scene scene = short_dam_break();
  TempDir dir;
  const fs::path reference = dir.path() / "reference", killed = dir.path() / "killed";
  std::ostringstream log;
  ASSERT_EQ(run_scene(scene, options_for(reference, reference_backend<TypeParam>()), log).end,
            RunEnd::completed);

  // Keep the periodic checkpoint as it is at the 100th step; then finish the run, and put the
  // kept checkpoint back: the directory is what a SIGKILL after that checkpoint leaves (later
  // snapshots and rows included).
  RunOptions periodic = options_for(killed, backend_of<TypeParam>());
  periodic.checkpoint_interval = 0.01;
  const fs::path kept = dir.path() / "kept.h5";
  long kept_step = -1;
  auto polls = std::make_shared<int>(0);
  periodic.stop_signal = [&, polls] {
    if (++*polls == 101) {
      kept_step = read_checkpoint(checkpoint_path(killed)).solver.steps;
      fs::copy_file(checkpoint_path(killed), kept);
    }
    return 0;
  };
  ASSERT_EQ(run_scene(scene, periodic, log).end, RunEnd::completed);
  EXPECT_GT(kept_step, 0);
  EXPECT_LT(kept_step, 100);
  fs::copy_file(kept, checkpoint_path(killed), fs::copy_options::overwrite_existing);

  RunOptions restart = options_for(killed, backend_of<TypeParam>());
  restart.restart = true;
  restart.checkpoint_interval = 0.01;
  ASSERT_EQ(run_scene(scene, restart, log).end, RunEnd::completed);
  expect_same_run(reference, killed);
}

TYPED_TEST(RunInterruptionTest, DivergenceKeepsAndNamesTheLastGoodSnapshot) {
  // A fixed step 65 times the acoustic limit: the particles leave the domain within a few steps.
  const Scene scene = short_dam_break({"time.dt=0.01", "time.end=1.0"});
  TempDir dir;
  std::ostringstream log;
  const RunResult r = run_scene(scene, options_for(dir.path(), backend_of<TypeParam>()), log);
  ASSERT_EQ(r.end, RunEnd::diverged);
  EXPECT_EQ(r.summary.status.rfind("failed: ", 0), 0u) << r.summary.status;
  EXPECT_NE(r.summary.status.find("The last good snapshot is kept: " + r.last_snapshot.string()),
            std::string::npos)
      << r.summary.status;
  EXPECT_TRUE(fs::is_regular_file(r.last_snapshot));
  EXPECT_TRUE(r.checkpoint.empty());
  EXPECT_FALSE(fs::exists(checkpoint_path(dir.path())));  // no checkpoint of a bad state
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "run.toml"));
  EXPECT_TRUE(temporary_files(dir.path()).empty());
}

TYPED_TEST(RunInterruptionTest, RestartWithAnotherSceneIsRefusedAndChangesNothing) {
  TempDir dir;
  std::ostringstream log;
  RunOptions first = options_for(dir.path(), backend_of<TypeParam>());
  first.stop_signal = stop_on_poll(20, SIGINT);
  ASSERT_EQ(run_scene(short_dam_break(), first, log).end, RunEnd::interrupted);
  const auto rows = series_rows(dir.path());

  RunOptions restart = options_for(dir.path(), backend_of<TypeParam>());
  restart.restart = true;
  EXPECT_THROW(run_scene(short_dam_break({"physics.gravity=[0.0, -1.0]"}), restart, log),
               CheckpointError);
  EXPECT_EQ(series_rows(dir.path()), rows);
  EXPECT_EQ(read_checkpoint(checkpoint_path(dir.path())).solver.steps, 19);

  TempDir empty;
  RunOptions nothing = options_for(empty.path() / "none", backend_of<TypeParam>());
  nothing.restart = true;
  EXPECT_THROW(run_scene(short_dam_break(), nothing, log), CheckpointError);
  EXPECT_FALSE(fs::exists(empty.path() / "none"));
}

}  // namespace
