// Master benchmarks with the host fixture plugin:
//  - MasterOverhead/N: N trivial components (explicit-Euler integrators in a ring, one scalar
//    connection each, every output recorded) on one thread; reports time per step per component.
//  - TwoThreadSpeedup/W: two independent fixture.busy components of equal cost (W logistic-map
//    iterations per step: W = 3000 is about 10 us on this machine kind, 30000 about 100 us), run on
//    1 and on 2 threads in every iteration; reports both times, their ratio (aim >= 1.6 from tens of
//    microseconds per step up), the fraction of steps the master ran on 2 threads, and `always2`,
//    the ratio when every step runs on 2 threads (RunOptions::adaptive = false): the step pool's
//    speed-up without the master's choice. W = 30 (0.1 us) is the smallest step: with batches of
//    thousands of such steps per hand-over it can still gain; `speedup` shows at least that the
//    master does not lose by having 2 threads.
//  - TwoLoopsSpeedup/W: the same with two closed loops (busy "plant" -> feedthrough gain -> plant),
//    the shape of two control loops side by side, with their exchange in each step.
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
  static const PluginRegistry registry({MECHSIM_HOST_FIXTURE_DIR});
  return registry;
}

RunOptions threads(unsigned n, bool adaptive = true) {
  RunOptions options;
  options.threads = n;
  options.adaptive = adaptive;
  return options;
}

std::string ring(int n, int steps) {
  std::string yaml = "experiment: {stop: " + std::to_string(steps) + ", step: 1}\ncomponents:\n";
  for (int i = 0; i < n; ++i) yaml += "  - {name: i" + std::to_string(i) + ", kind: fixture.integrator}\n";
  yaml += "connections:\n";
  for (int i = 0; i < n; ++i) yaml += "  - i" + std::to_string(i) + ".x -> i" + std::to_string((i + 1) % n) + ".u\n";
  return yaml;
}

void MasterOverhead(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  constexpr int kSteps = 2000;
  const Scenario scenario = parseScenario(ring(n, kSteps), "ring.yaml");
  DiscardSink sink;
  for (auto _ : state) {
    state.PauseTiming();
    Diagram d = Diagram::build(scenario, plugins());
    state.ResumeTiming();
    runDiagram(d, sink, threads(1));
  }
  state.counters["per_step_per_component"] =
      benchmark::Counter(static_cast<double>(kSteps) * n, benchmark::Counter::kIsIterationInvariantRate |
                                                              benchmark::Counter::kInvert);
}
BENCHMARK(MasterOverhead)->Arg(1)->Arg(8)->Arg(64)->Unit(benchmark::kMillisecond);

// At least 5000 steps, the length of the shipped scenarios (5 s and 10 s at 1 ms): the master's choice
// of threads costs a few trial steps at the start of a run, as in every real run; fine-grained
// components get more steps (10^7 iterations per component), so that a run is not only a start.
int stepsFor(long work) { return static_cast<int>(std::clamp(10000000L / std::max(work, 1L), 5000L, 1000000L)); }

// Wall time of one run; `parallel` gets the fraction of steps on more than one thread.
double seconds(const Scenario& scenario, unsigned n, double& parallel, bool adaptive = true) {
  Diagram d = Diagram::build(scenario, plugins());
  DiscardSink sink;
  const auto start = std::chrono::steady_clock::now();
  const RunStatistics s = runDiagram(d, sink, threads(n, adaptive));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  parallel = static_cast<double>(s.parallelSteps) / static_cast<double>(s.steps);
  return wall;
}

void compareThreads(benchmark::State& state, const std::string& yaml) {
  const Scenario scenario = parseScenario(yaml, "busy.yaml");
  double one = 0.0, two = 0.0, fixed = 0.0, parallel = 0.0, fraction = 0.0;
  for (auto _ : state) {
    one += seconds(scenario, 1, fraction);
    two += seconds(scenario, 2, fraction);
    parallel += fraction;
    fixed += seconds(scenario, 2, fraction, false);
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["t1_ms"] = 1e3 * one / iterations;
  state.counters["t2_ms"] = 1e3 * two / iterations;
  state.counters["speedup"] = one / two;
  state.counters["parallel"] = parallel / iterations;
  state.counters["always2"] = one / fixed;
}

void TwoThreadSpeedup(benchmark::State& state) {
  const std::string work = std::to_string(state.range(0));
  compareThreads(state, "experiment: {stop: " + std::to_string(stepsFor(state.range(0))) + ", step: 1}\n"
                        "components:\n"
                        "  - {name: a, kind: fixture.busy, parameters: {work: " + work + "}}\n"
                        "  - {name: b, kind: fixture.busy, parameters: {work: " + work + "}}\n");
}
BENCHMARK(TwoThreadSpeedup)->Arg(30)->Arg(3000)->Arg(15000)->Arg(30000)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void TwoLoopsSpeedup(benchmark::State& state) {
  const std::string work = std::to_string(state.range(0));
  std::string yaml = "experiment: {stop: " + std::to_string(stepsFor(state.range(0))) + ", step: 1}\ncomponents:\n";
  for (const char* loop : {"a", "b"})
    yaml += std::string("  - {name: ") + loop + "_plant, kind: fixture.busy, parameters: {work: " + work + "}}\n" +
            "  - {name: " + loop + "_ctrl, kind: fixture.gain, parameters: {k: 0.5}}\n";
  yaml += "connections: [a_plant.y -> a_ctrl.u0, a_ctrl.y0 -> a_plant.u, b_plant.y -> b_ctrl.u0, b_ctrl.y0 -> b_plant.u]\n";
  compareThreads(state, yaml);
}
BENCHMARK(TwoLoopsSpeedup)->Arg(30)->Arg(3000)->Arg(15000)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
