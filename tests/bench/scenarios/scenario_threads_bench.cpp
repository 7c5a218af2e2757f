// Two threads on shipped scenarios. Every iteration runs the scenario for its first
// second on one thread and then on two (RunOptions default: the master decides per step whether
// the second thread pays) and reports:
//   t1_s, t2_s   wall time of each run;
//   speedup      t1_s / t2_s;
//   bound        the load-balance bound, t1_s / the time of the most expensive component in the
//                one-thread run (its doStep, getReal and setReal calls): no schedule of whole
//                components can do better;
//   of_bound     speedup / bound;
//   parallel     the fraction of steps the master ran on two threads.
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
  RunStatistics statistics;
};

Timed runOnce(const Scenario& scenario, unsigned threads) {
  Diagram d = Diagram::build(scenario, plugins());
  DiscardSink sink;
  RunOptions options;
  options.threads = threads;
  options.timeComponents = threads == 1;
  const auto start = std::chrono::steady_clock::now();
  RunStatistics statistics = runDiagram(d, sink, options);
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), std::move(statistics)};
}

void ScenarioThreads(benchmark::State& state, const std::string& file) {
  Scenario scenario = loadScenario(std::string(MECHSIM_SCENARIO_DIR) + "/" + file);
  applyStop(scenario, "1");
  double one = 0.0, two = 0.0, heaviest = 0.0, parallel = 0.0;
  for (auto _ : state) {
    const Timed a = runOnce(scenario, 1);
    const Timed b = runOnce(scenario, 2);
    one += a.wall;
    two += b.wall;
    heaviest += *std::max_element(a.statistics.componentSeconds.begin(), a.statistics.componentSeconds.end());
    parallel += static_cast<double>(b.statistics.parallelSteps) / static_cast<double>(b.statistics.steps);
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["t1_s"] = one / iterations;
  state.counters["t2_s"] = two / iterations;
  state.counters["speedup"] = one / two;
  state.counters["bound"] = one / heaviest;
  state.counters["of_bound"] = (one / two) / (one / heaviest);
  state.counters["parallel"] = parallel / iterations;
}
BENCHMARK_CAPTURE(ScenarioThreads, two_rus6_tracking, "two_rus6_tracking.yaml")->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK_CAPTURE(ScenarioThreads, two_mechanisms, "two_mechanisms.yaml")->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK_CAPTURE(ScenarioThreads, rus6_tracking, "rus6_tracking.yaml")->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace
