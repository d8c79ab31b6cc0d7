#include "study/run_launcher.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>

extern char** environ;

namespace capsph {

namespace {

using Clock = std::chrono::steady_clock;

std::vector<std::string> child_environment() {
  std::vector<std::string> env;
  bool has_bind = false;
  for (char** e = environ; e && *e; ++e) {
    env.emplace_back(*e);
    if (env.back().rfind("OMP_PROC_BIND=", 0) == 0) has_bind = true;
  }
  if (!has_bind) env.emplace_back("OMP_PROC_BIND=false");
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& words) {
  std::vector<char*> p;
  for (auto& w : words) p.push_back(w.data());
  p.push_back(nullptr);
  return p;
}

// Starts one child with stdin from /dev/null and stdout + stderr into the log; returns its pid,
// or -1 with `error` set.
pid_t spawn(const ChildJob& job, const std::string& executable, std::vector<std::string>& env,
            std::string& error) {
  std::vector<std::string> argv{job.name};
  argv.insert(argv.end(), job.arguments.begin(), job.arguments.end());
  std::vector<char*> argp = pointers(argv), envp = pointers(env);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = job.log.string();
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, executable.c_str(), &actions, nullptr, argp.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    error = "cannot start " + executable + " (log " + log + "): " + std::strerror(rc);
    return -1;
  }
  return pid;
}

}  // namespace

LaunchReport launch_children(const std::vector<ChildJob>& jobs, int max_jobs,
                             const std::string& executable,
                             const std::function<void(const ChildJob&)>& started,
                             const std::function<void(const ChildOutcome&)>& finished,
                             const std::function<bool()>& should_stop) {
  LaunchReport report;
  report.outcomes.resize(jobs.size());
  std::vector<std::string> env = child_environment();
  const std::string program = executable.empty() ? "/proc/self/exe" : executable;
  struct Running {
    std::size_t index;
    Clock::time_point start;
  };
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  const std::size_t limit = max_jobs > 0 ? static_cast<std::size_t>(max_jobs) : 1;
  while (next < jobs.size() || !running.empty()) {
    if (should_stop && should_stop()) report.stopped = true;
    while (!report.stopped && next < jobs.size() && running.size() < limit) {
      const std::size_t i = next++;
      ChildOutcome& o = report.outcomes[i];
      o.name = jobs[i].name;
      const pid_t pid = spawn(jobs[i], program, env, o.error);
      if (pid < 0) {
        if (finished) finished(o);
        continue;
      }
      o.started = true;
      running[pid] = Running{i, Clock::now()};
      if (started) started(jobs[i]);
      report.max_parallel = std::max(report.max_parallel, static_cast<int>(running.size()));
    }
    if (running.empty()) {
      if (report.stopped) break;
      continue;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;  // ECHILD: nothing left to wait for (should not happen with `running` non-empty)
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    ChildOutcome& o = report.outcomes[it->second.index];
    o.wall_seconds = std::chrono::duration<double>(Clock::now() - it->second.start).count();
    o.exit_code = WIFEXITED(status)     ? WEXITSTATUS(status)
                  : WIFSIGNALED(status) ? 128 + WTERMSIG(status)
                                        : -1;
    running.erase(it);
    if (finished) finished(o);
  }
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (report.outcomes[i].name.empty()) report.outcomes[i].name = jobs[i].name;
  return report;
}

}  // namespace capsph
