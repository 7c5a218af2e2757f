#pragma once
// Which thread steps which island: longest processing time first (Graham's LPT rule), each island in
// turn to the thread with the least work so far. Thread 0 is the master's calling thread; it also
// records the row, so it starts with `callerWork`. Its makespan is at most 4/3 of the optimum, and
// exact for two islands on two threads.
#include <cstddef>
#include <vector>

namespace mechsim::host {

// `cost[i]` is island i's time per step (any unit, >= 0). Returns per thread the islands it steps,
// most expensive first; ties go to the lower island index and the lower thread, so the result is
// reproducible.
std::vector<std::vector<std::size_t>> partitionIslands(const std::vector<double>& cost, unsigned threads,
                                                       double callerWork = 0.0);

// The most loaded thread's work per step under `lists` (thread 0 with `callerWork`): what a new
// partition must improve on to be worth moving islands between threads.
double makespan(const std::vector<std::vector<std::size_t>>& lists, const std::vector<double>& cost,
                double callerWork = 0.0);

}  // namespace mechsim::host
