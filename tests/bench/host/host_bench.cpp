// Master benchmarks with the host fixture plugin:
//  - MasterOverhead/N: N trivial components (explicit-Euler integrators in a ring, one scalar
//    connection each, every output recorded) on one thread; reports time per step per component.
//  - TwoThreadSpeedup: two independent fixture.busy components of equal cost, run on 1 and on 2
//    threads in every iteration; reports both times and their ratio (aim >= 1.7).
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "mechsim/host/diagram.hpp"
#include "mechsim/host/master.hpp"
#include "mechsim/host/scenario.hpp"

namespace {

using namespace mechsim::host;

class NullSink : public ResultSink {
 public:
  void begin(const std::vector<std::string>&) override {}
  void row(double, const std::vector<double>& values) override { benchmark::DoNotOptimize(values.data()); }
};

const PluginRegistry& plugins() {
  static const PluginRegistry registry({MECHSIM_HOST_FIXTURE_DIR});
  return registry;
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
  NullSink sink;
  for (auto _ : state) {
    state.PauseTiming();
    Diagram d = Diagram::build(scenario, plugins());
    state.ResumeTiming();
    runDiagram(d, sink, {1, {}, {}});
  }
  state.counters["per_step_per_component"] =
      benchmark::Counter(static_cast<double>(kSteps) * n, benchmark::Counter::kIsIterationInvariantRate |
                                                              benchmark::Counter::kInvert);
}
BENCHMARK(MasterOverhead)->Arg(1)->Arg(8)->Arg(64)->Unit(benchmark::kMillisecond);

double seconds(const Scenario& scenario, unsigned threads) {
  Diagram d = Diagram::build(scenario, plugins());
  NullSink sink;
  const auto start = std::chrono::steady_clock::now();
  runDiagram(d, sink, {threads, {}, {}});
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void TwoThreadSpeedup(benchmark::State& state) {
  // ~0.1 ms of arithmetic per component and step: large against the pool's hand-off.
  const Scenario scenario = parseScenario(
      "experiment: {stop: 200, step: 1}\n"
      "components:\n"
      "  - {name: a, kind: fixture.busy, parameters: {work: 30000}}\n"
      "  - {name: b, kind: fixture.busy, parameters: {work: 30000}}\n",
      "busy.yaml");
  double one = 0.0, two = 0.0;
  for (auto _ : state) {
    one += seconds(scenario, 1);
    two += seconds(scenario, 2);
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["t1_ms"] = 1e3 * one / iterations;
  state.counters["t2_ms"] = 1e3 * two / iterations;
  state.counters["speedup"] = one / two;
}
BENCHMARK(TwoThreadSpeedup)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
