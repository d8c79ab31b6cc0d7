#pragma once
// Which process runs which of a study's runs when the study is spread over MPI ranks
// (docs/study.md, "Over MPI"). Every rank computes the same assignment from the same plan, so
// none has to be told its share. Longest first, each to the least loaded rank (ties: the lower
// rank): the classic LPT rule, within 4/3 of the best possible makespan, and the runs' costs
// differ (slow speeds move longer, quasi-static runs hold).
#include <cstddef>
#include <vector>

namespace capsph {

// The rank (0 .. ranks-1) of each item, from its expected cost (e.g. simulated seconds); costs
// equal to each other keep their order. ranks < 1 counts as 1.
std::vector<int> assign_to_ranks(const std::vector<double>& costs, int ranks);

// The items assigned to `rank`, in their original order.
std::vector<std::size_t> items_of_rank(const std::vector<int>& assignment, int rank);

}  // namespace capsph
