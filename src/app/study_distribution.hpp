#pragma once
// The runs of a study spread over the ranks of an MPI launch (docs/study.md, "Over MPI"): every
// rank is given the same list of child jobs, runs its share (study/run_schedule.hpp) as child
// processes, up to `per_rank` at once, and rank 0 receives every outcome with the rank and host
// that ran it. With one rank this is launch_children.
#include "app/study_ranks.hpp"
#include "study/run_launcher.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace capsph {

struct DistributedOutcome {
  ChildOutcome outcome;
  int rank = 0;
  std::string host;
};

struct DistributedReport {
  std::vector<DistributedOutcome> outcomes;  // on rank 0, in the order of the jobs; empty elsewhere
  int max_parallel = 0;                      // on rank 0: the ranks' most children at once, summed
};

// `costs[k]`: job k's expected cost (simulated seconds), for the assignment. Progress lines go
// to `out`, prefixed "[rank R] " when there are several ranks; should_stop as in
// launch_children (each rank asks its own).
DistributedReport run_distributed(const StudyRanks& ranks, const std::vector<ChildJob>& jobs,
                                  const std::vector<double>& costs, int per_rank, std::ostream& out,
                                  const std::function<bool()>& should_stop);

}  // namespace capsph
