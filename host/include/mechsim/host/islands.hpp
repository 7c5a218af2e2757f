#pragma once
// The islands of a diagram: its parts that no connection joins. An island's components depend only
// on each other, so one thread can step it and run its exchange without waiting for the rest; the
// master spreads whole islands over its threads (host/README.md, "Threads").
#include <cstddef>
#include <vector>

#include "mechsim/host/exchange_plan.hpp"

namespace mechsim::host {

struct Island {
  std::vector<std::size_t> instances;  // ascending
  // The step exchange actions that touch it, in plan order, with slots renumbered from 0.
  std::vector<ExchangeAction> step;
  std::size_t slotCount = 0;
};

// Islands in the order of their first instance; every instance is in exactly one.
std::vector<Island> findIslands(std::size_t instanceCount, const std::vector<Link>& links,
                                const std::vector<ExchangeAction>& step);

}  // namespace mechsim::host
