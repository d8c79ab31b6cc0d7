#include "app/study_distribution.hpp"

#include "study/run_schedule.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <sstream>

namespace capsph {

namespace {

// One outcome per line, tab-separated: job index, started, exit code, wall seconds (%.17g, so
// they read back exactly), the reason it did not start (tabs and newlines made spaces).
std::string encode(const std::vector<std::size_t>& mine, const LaunchReport& report) {
  std::ostringstream o;
  o << report.max_parallel << "\n";
  for (std::size_t k = 0; k < mine.size(); ++k) {
    const ChildOutcome& c = report.outcomes[k];
    std::string error = c.error;
    for (char& ch : error)
      if (ch == '\t' || ch == '\n') ch = ' ';
    char wall[32];
    std::snprintf(wall, sizeof wall, "%.17g", c.wall_seconds);
    o << mine[k] << '\t' << (c.started ? 1 : 0) << '\t' << c.exit_code << '\t' << wall << '\t'
      << error << "\n";
  }
  return o.str();
}

// Decodes one rank's text into `out` (indexed by job); returns the rank's max_parallel.
int decode(const std::string& text, int rank, const std::string& host,
           const std::vector<ChildJob>& jobs, std::vector<DistributedOutcome>& out) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const int max_parallel = std::atoi(line.c_str());
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string index, started, code, wall, error;
    std::getline(fields, index, '\t');
    std::getline(fields, started, '\t');
    std::getline(fields, code, '\t');
    std::getline(fields, wall, '\t');
    std::getline(fields, error);
    const std::size_t k = std::stoul(index);
    DistributedOutcome& d = out.at(k);
    d.outcome.name = jobs.at(k).name;
    d.outcome.started = started == "1";
    d.outcome.exit_code = std::atoi(code.c_str());
    d.outcome.wall_seconds = std::strtod(wall.c_str(), nullptr);
    d.outcome.error = error;
    d.rank = rank;
    d.host = host;
  }
  return max_parallel;
}

}  // namespace

DistributedReport run_distributed(const StudyRanks& ranks, const std::vector<ChildJob>& jobs,
                                  const std::vector<double>& costs, int per_rank, std::ostream& out,
                                  const std::function<bool()>& should_stop) {
  std::vector<std::size_t> mine = items_of_rank(assign_to_ranks(costs, ranks.size()), ranks.rank());
  // Longest first on the rank's own cores too: a long run started last would run alone at the
  // end (docs/study.md, Scheduling).
  std::stable_sort(mine.begin(), mine.end(),
                   [&costs](std::size_t a, std::size_t b) { return costs[a] > costs[b]; });
  std::vector<ChildJob> my_jobs;
  for (std::size_t k : mine) my_jobs.push_back(jobs[k]);
  const std::string prefix =
      ranks.size() > 1 ? "[rank " + std::to_string(ranks.rank()) + "] " : std::string();
  std::size_t done = 0;
  const LaunchReport report = launch_children(
      my_jobs, per_rank, "",
      [&](const ChildJob& j) { out << prefix << "  started  " << j.name << "\n"
                                   << std::flush; },
      [&](const ChildOutcome& o) {
        ++done;
        out << prefix << "  [" << done << "/" << my_jobs.size() << "] " << o.name;
        if (o.succeeded())
          out << " done (" << static_cast<long>(o.wall_seconds + 0.5) << " s)\n";
        else if (!o.started)
          out << " FAILED: " << o.error << "\n";
        else
          for (const ChildJob& j : my_jobs)
            if (j.name == o.name)
              out << " FAILED (exit " << o.exit_code << "), log " << j.log.string() << "\n";
        out << std::flush;
      },
      should_stop);

  const std::vector<std::string> texts = ranks.gather(std::to_string(ranks.rank()) + "\t" +
                                                      ranks.host() + "\n" + encode(mine, report));
  DistributedReport merged;
  if (!ranks.root()) return merged;
  merged.outcomes.resize(jobs.size());
  for (std::size_t k = 0; k < jobs.size(); ++k) merged.outcomes[k].outcome.name = jobs[k].name;
  for (const std::string& text : texts) {
    const std::size_t tab = text.find('\t'), newline = text.find('\n');
    const int rank = std::atoi(text.substr(0, tab).c_str());
    const std::string host = text.substr(tab + 1, newline - tab - 1);
    merged.max_parallel += decode(text.substr(newline + 1), rank, host, jobs, merged.outcomes);
  }
  return merged;
}

}  // namespace capsph
