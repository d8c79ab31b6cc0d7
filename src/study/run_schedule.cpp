#include "study/run_schedule.hpp"

#include <algorithm>
#include <numeric>

namespace capsph {

std::vector<int> assign_to_ranks(const std::vector<double>& costs, int ranks) {
  const int n_ranks = std::max(1, ranks);
  std::vector<std::size_t> order(costs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&costs](std::size_t a, std::size_t b) { return costs[a] > costs[b]; });
  std::vector<double> load(static_cast<std::size_t>(n_ranks), 0.0);
  std::vector<int> rank_of(costs.size(), 0);
  for (std::size_t item : order) {
    const auto least = std::min_element(load.begin(), load.end());  // the first of equal loads
    rank_of[item] = static_cast<int>(least - load.begin());
    *least += costs[item];
  }
  return rank_of;
}

std::vector<std::size_t> items_of_rank(const std::vector<int>& assignment, int rank) {
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < assignment.size(); ++i)
    if (assignment[i] == rank) mine.push_back(i);
  return mine;
}

}  // namespace capsph
