// The assignment of a study's runs to MPI ranks (study/run_schedule.hpp): every run to exactly
// one rank, the LPT rule's loads against a brute-force optimum, and the same answer every time.
#include "study/run_schedule.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace {

using namespace capsph;

double makespan(const std::vector<double>& costs, const std::vector<int>& rank_of, int ranks) {
  std::vector<double> load(static_cast<std::size_t>(ranks), 0.0);
  for (std::size_t i = 0; i < costs.size(); ++i)
    load[static_cast<std::size_t>(rank_of[i])] += costs[i];
  return *std::max_element(load.begin(), load.end());
}

// The smallest makespan over every assignment (ranks^n of them; n is small here).
double best_makespan(const std::vector<double>& costs, int ranks) {
  std::vector<int> rank_of(costs.size(), 0);
  double best = 1e300;
  while (true) {
    best = std::min(best, makespan(costs, rank_of, ranks));
    std::size_t k = 0;
    while (k < rank_of.size() && ++rank_of[k] == ranks) rank_of[k++] = 0;
    if (k == rank_of.size()) return best;
  }
}

TEST(StudySchedule, EveryRunGoesToOneRankWithinTheLptBound) {
  // Costs like a study's: moving times of several speeds, quasi-static runs longer.
  const std::vector<double> costs{0.012, 0.008, 0.004, 0.002, 0.002, 0.02, 0.012, 0.008, 0.004};
  for (int ranks = 1; ranks <= 4; ++ranks) {
    SCOPED_TRACE(ranks);
    const std::vector<int> rank_of = assign_to_ranks(costs, ranks);
    ASSERT_EQ(rank_of.size(), costs.size());
    std::size_t total = 0;
    for (int r = 0; r < ranks; ++r) total += items_of_rank(rank_of, r).size();
    EXPECT_EQ(total, costs.size());
    for (int r : rank_of) EXPECT_TRUE(r >= 0 && r < ranks);
    // Graham's bound for longest-first: makespan <= (4/3 - 1/(3 m)) * optimum.
    const double bound = (4.0 / 3 - 1.0 / (3 * ranks)) * best_makespan(costs, ranks);
    EXPECT_LE(makespan(costs, rank_of, ranks), bound * (1 + 1e-12));
    EXPECT_EQ(assign_to_ranks(costs, ranks), rank_of);  // deterministic: every rank agrees
  }
}

TEST(StudySchedule, OneRankTakesEverythingInOrder) {
  const std::vector<double> costs{3, 1, 2};
  EXPECT_EQ(assign_to_ranks(costs, 1), (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(assign_to_ranks(costs, 0), (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(items_of_rank(assign_to_ranks(costs, 1), 0), (std::vector<std::size_t>{0, 1, 2}));
  // More ranks than runs: one each, the longest on rank 0, some ranks idle.
  EXPECT_EQ(assign_to_ranks(costs, 5), (std::vector<int>{0, 2, 1}));
}

}  // namespace
