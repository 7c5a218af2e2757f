#include "mechsim/host/islands.hpp"

#include <algorithm>
#include <numeric>

namespace mechsim::host {

namespace {

// Union-find over instances, joined along every link.
class Components {
 public:
  explicit Components(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t root(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) {
    a = root(a);
    b = root(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);  // the root stays the smallest instance
  }

 private:
  std::vector<std::size_t> parent_;
};

}  // namespace

std::vector<Island> findIslands(std::size_t instanceCount, const std::vector<Link>& links,
                                const std::vector<ExchangeAction>& step) {
  Components components(instanceCount);
  for (const auto& l : links) components.join(l.fromInstance, l.toInstance);
  std::vector<Island> islands;
  std::vector<std::size_t> islandOf(instanceCount);
  std::vector<std::size_t> islandOfRoot(instanceCount, instanceCount);
  for (std::size_t i = 0; i < instanceCount; ++i) {
    std::size_t& island = islandOfRoot[components.root(i)];
    if (island == instanceCount) {
      island = islands.size();
      islands.emplace_back();
    }
    islandOf[i] = island;
    islands[island].instances.push_back(i);
  }
  // A slot is written by one output and read by inputs of the same island, so islands may number
  // their slots independently; a getOutputs always precedes the setInputs that read its slots.
  constexpr std::size_t kUnset = static_cast<std::size_t>(-1);
  std::vector<std::size_t> local;
  for (const auto& a : step) {
    Island& island = islands[islandOf[a.instance]];
    ExchangeAction copy = a;
    for (std::size_t& s : copy.slots) {
      if (s >= local.size()) local.resize(s + 1, kUnset);
      if (local[s] == kUnset) local[s] = island.slotCount++;
      s = local[s];
    }
    island.step.push_back(std::move(copy));
  }
  return islands;
}

}  // namespace mechsim::host
