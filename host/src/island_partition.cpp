#include "mechsim/host/island_partition.hpp"

#include <algorithm>
#include <numeric>

namespace mechsim::host {

std::vector<std::vector<std::size_t>> partitionIslands(const std::vector<double>& cost, unsigned threads,
                                                       double callerWork) {
  std::vector<std::size_t> order(cost.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  std::vector<std::vector<std::size_t>> lists(threads);
  std::vector<double> load(threads, 0.0);
  load[0] = callerWork;
  for (std::size_t i : order) {
    const auto least = std::min_element(load.begin(), load.end()) - load.begin();
    lists[least].push_back(i);
    load[least] += cost[i];
  }
  return lists;
}

double makespan(const std::vector<std::vector<std::size_t>>& lists, const std::vector<double>& cost,
                double callerWork) {
  double most = 0.0;
  for (std::size_t j = 0; j < lists.size(); ++j) {
    double load = j == 0 ? callerWork : 0.0;
    for (std::size_t i : lists[j]) load += cost[i];
    most = std::max(most, load);
  }
  return most;
}

}  // namespace mechsim::host
