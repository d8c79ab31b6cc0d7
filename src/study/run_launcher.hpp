#pragma once
// Child processes of the study: each run is a separate `capsph run` process (posix_spawn, no
// shell), its stdout and stderr written to its own log file, at most `jobs` at once. Separate
// processes rather than threads: every run has its own Kokkos instance, thread count and signal
// handling, and a run that crashes or diverges cannot take the others down.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace capsph {

struct ChildJob {
  std::string name;
  std::vector<std::string> arguments;  // argv[1..]; argv[0] is the job's name
  std::filesystem::path log;           // stdout and stderr (created or truncated)
};

struct ChildOutcome {
  std::string name;
  bool started = false;
  int exit_code = -1;  // the exit status, or 128 + signal when a signal killed it
  double wall_seconds = 0;
  std::string error;  // why it did not start
  bool succeeded() const { return started && exit_code == 0; }
};

struct LaunchReport {
  std::vector<ChildOutcome> outcomes;  // in the order of the jobs
  int max_parallel = 0;                // most children alive at one moment
  bool stopped = false;                // should_stop() ended the launching early
};

// Runs every job with `executable` (default: this program, /proc/self/exe), at most `jobs`
// concurrently, in the order given. `started(job)` and `finished(outcome)` report progress.
// Children inherit the environment; OMP_PROC_BIND=false is added unless it is set, because
// OpenMP's binding would pin every single-threaded child to the same first core. When
// should_stop() turns true (SIGINT/SIGTERM, which the children receive too), no further job is
// started; the running ones are waited for.
LaunchReport launch_children(const std::vector<ChildJob>& jobs, int max_jobs,
                             const std::string& executable,
                             const std::function<void(const ChildJob&)>& started,
                             const std::function<void(const ChildOutcome&)>& finished,
                             const std::function<bool()>& should_stop);

}  // namespace capsph
