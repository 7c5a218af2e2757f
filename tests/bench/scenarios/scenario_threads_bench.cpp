// Two threads on shipped scenarios over their full horizon (5 s and 10 s at 1 ms: 5000 and 10 000
// communication steps, what a user runs). Every iteration runs the scenario on one thread, on two
// (RunOptions default: the master decides per batch of steps whether the second thread pays) and once more on
// one thread with component timing, and reports:
//   t1_s, t2_s   wall time of the untimed runs;
//   speedup      t1_s / t2_s;
//   bound        the load-balance bound: the timed run's time / the time of its most expensive
//                island (the calls of its components, doStep, getReal and setReal). An island steps
//                on one thread with its exchange, so no schedule of whole islands does better (two
//                equal loops: just under 2). The bound comes from its own run because the clock reads
//                of component timing would slow t1_s;
//   of_bound     speedup / bound;
//   parallel     the fraction of steps the master ran on two threads;
//   always2      t1_s / the time with every step on two threads (RunOptions::adaptive = false).
// two_rus6_tracking: two equal loops (aim speedup >= 1.6); two_mechanisms: unequal loops (aim
// of_bound >= 0.9); rus6_tracking: one loop, where a second thread cannot pay (aim speedup ~ 1).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <string>

#include "mechsim/host/diagram.hpp"
#include "mechsim/host/master.hpp"
#include "mechsim/host/scenario.hpp"

namespace {

using namespace mechsim::host;

const PluginRegistry& plugins() {
  static const PluginRegistry registry(PluginRegistry::defaultSearchPath());
  return registry;
}

struct Timed {
  double wall;
  double parallel;  // fraction of steps on more than one thread
  double heaviest;  // seconds of the most expensive island (with timeComponents)
};

Timed runOnce(const Scenario& scenario, unsigned threads, bool timeComponents, bool adaptive = true) {
  Diagram d = Diagram::build(scenario, plugins());
  DiscardSink sink;
  RunOptions options;
  options.threads = threads;
  options.timeComponents = timeComponents;
  options.adaptive = adaptive;
  const auto start = std::chrono::steady_clock::now();
  const RunStatistics s = runDiagram(d, sink, options);
  Timed timed{std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              static_cast<double>(s.parallelSteps) / static_cast<double>(s.steps), 0.0};
  for (const Island& island : d.islands()) {
    double seconds = 0.0;
    for (std::size_t i : island.instances) seconds += timeComponents ? s.componentSeconds[i] : 0.0;
    timed.heaviest = std::max(timed.heaviest, seconds);
  }
  return timed;
}

void ScenarioThreads(benchmark::State& state, const std::string& file) {
  const Scenario scenario = loadScenario(std::string(MECHSIM_SCENARIO_DIR) + "/" + file);
  double one = 0.0, two = 0.0, fixed = 0.0, bound = 0.0, parallel = 0.0;
  for (auto _ : state) {
    one += runOnce(scenario, 1, false).wall;
    const Timed b = runOnce(scenario, 2, false);
    two += b.wall;
    parallel += b.parallel;
    fixed += runOnce(scenario, 2, false, false).wall;
    const Timed c = runOnce(scenario, 1, true);
    bound += c.wall / c.heaviest;
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["t1_s"] = one / iterations;
  state.counters["t2_s"] = two / iterations;
  state.counters["speedup"] = one / two;
  state.counters["bound"] = bound / iterations;
  state.counters["of_bound"] = (one / two) / (bound / iterations);
  state.counters["parallel"] = parallel / iterations;
  state.counters["always2"] = one / fixed;
}
BENCHMARK_CAPTURE(ScenarioThreads, two_rus6_tracking, "two_rus6_tracking.yaml")->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK_CAPTURE(ScenarioThreads, two_mechanisms, "two_mechanisms.yaml")->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK_CAPTURE(ScenarioThreads, rus6_tracking, "rus6_tracking.yaml")->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace
