// Child processes of the study (study/run_launcher.hpp), with /bin/sh as the child: exit codes
// and signals are reported, stdout and stderr go to the job's log, no more than `jobs` children
// run at once, and a stop request starts nothing further.
#include "study/run_launcher.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

namespace {

using capsph::ChildJob;
using capsph::launch_children;

ChildJob shell(const capsph::testing::TempDir& dir, const std::string& name,
               const std::string& script) {
  return ChildJob{name, {"-c", script}, dir.path() / (name + ".log")};
}

TEST(StudyLauncher, ExitCodesSignalsAndLogs) {
  capsph::testing::TempDir dir;
  const std::vector<ChildJob> jobs{
      shell(dir, "ok", "echo out; echo err >&2; echo \"$OMP_PROC_BIND\""),
      shell(dir, "three", "exit 3"),
      shell(dir, "killed", "kill -TERM $$"),
  };
  int finished = 0;
  const auto r = launch_children(
      jobs, 2, "/bin/sh", nullptr, [&](const capsph::ChildOutcome&) { ++finished; }, nullptr);
  ASSERT_EQ(r.outcomes.size(), 3u);
  EXPECT_EQ(finished, 3);
  EXPECT_TRUE(r.outcomes[0].succeeded());
  EXPECT_EQ(r.outcomes[1].exit_code, 3);
  EXPECT_EQ(r.outcomes[2].exit_code, 128 + 15);
  const std::string log = capsph::testing::read_text(dir.path() / "ok.log");
  EXPECT_NE(log.find("out\n"), std::string::npos);
  EXPECT_NE(log.find("err\n"), std::string::npos);
  // OMP_PROC_BIND is passed on when set (ctest sets it to false), else false is added.
  EXPECT_NE(log.find("false\n"), std::string::npos) << log;
}

TEST(StudyLauncher, AtMostJobsAtOnce) {
  capsph::testing::TempDir dir;
  std::vector<ChildJob> jobs;
  for (int i = 0; i < 5; ++i) jobs.push_back(shell(dir, "sleep" + std::to_string(i), "sleep 0.2"));
  const auto r = launch_children(jobs, 2, "/bin/sh", nullptr, nullptr, nullptr);
  EXPECT_EQ(r.max_parallel, 2);
  for (const auto& o : r.outcomes) EXPECT_TRUE(o.succeeded()) << o.name;
}

TEST(StudyLauncher, StopStartsNothingMoreAndMissingProgramIsReported) {
  capsph::testing::TempDir dir;
  const std::vector<ChildJob> jobs{shell(dir, "a", "exit 0"), shell(dir, "b", "exit 0")};
  const auto stopped = launch_children(jobs, 1, "/bin/sh", nullptr, nullptr, [] { return true; });
  EXPECT_TRUE(stopped.stopped);
  EXPECT_FALSE(stopped.outcomes[0].started);
  EXPECT_FALSE(stopped.outcomes[1].started);
  const auto missing =
      launch_children({jobs[0]}, 1, "/nonexistent/program", nullptr, nullptr, nullptr);
  // posix_spawn reports a failed exec either as an error or as a child exiting 127.
  const auto& o = missing.outcomes[0];
  EXPECT_FALSE(o.succeeded());
  EXPECT_TRUE(!o.started ? o.error.find("/nonexistent/program") != std::string::npos
                         : o.exit_code == 127);
}

}  // namespace
