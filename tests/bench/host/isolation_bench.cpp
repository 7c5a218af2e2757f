// The cost of running a component in a worker process (`isolation: process`), side by side with
// the same run in the host's process, in each iteration:
//  - IsolationOverhead: src -> x -> g (fixture.source, .integrator, .gain) with only x isolated, so
//    that each step makes the calls of a component connected on both sides: doStep, getReal
//    (exchange), setReal, getReal (record). Reports the times per step with x in the host's process
//    and isolated, and their difference, the overhead of isolation per component and step (aim
//    < 20 us).
//  - Rus6PlantIsolation: the first 0.5 s of scenarios/rus6_tracking.yaml with only the plant
//    isolated against none; reports both times and their ratio.
// Workers are started outside the timed part (Diagram::build), as they are once per run.
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "mechsim/host/diagram.hpp"
#include "mechsim/host/master.hpp"
#include "mechsim/host/scenario.hpp"

namespace {

using namespace mechsim::host;

const PluginRegistry& plugins() {
  static const PluginRegistry registry(PluginRegistry::defaultSearchPath({MECHSIM_HOST_FIXTURE_DIR}));
  return registry;
}

double runSeconds(const Scenario& scenario, const IsolationOptions& isolation) {
  Diagram d = Diagram::build(scenario, plugins(), {}, isolation);
  DiscardSink sink;
  RunOptions options;
  options.threads = 1;
  const auto start = std::chrono::steady_clock::now();
  runDiagram(d, sink, options);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void IsolationOverhead(benchmark::State& state) {
  constexpr int kSteps = 10000;
  const Scenario scenario = parseScenario(
      "experiment: {stop: " + std::to_string(kSteps) + ", step: 1}\n"
      "components:\n  - {name: src, kind: fixture.source, parameters: {slope: 1e-3}}\n"
      "  - {name: x, kind: fixture.integrator}\n  - {name: g, kind: fixture.gain}\n"
      "connections: [src.y0 -> x.u, x.x -> g.u0]\n",
      "chain.yaml");
  Scenario isolatedX = scenario;
  isolatedX.components[1].isolation = Isolation::process;
  double local = 0.0, isolated = 0.0;
  for (auto _ : state) {
    local += runSeconds(scenario, {});
    isolated += runSeconds(isolatedX, {});
  }
  const double steps = static_cast<double>(state.iterations()) * kSteps;
  state.counters["in_process_us"] = 1e6 * local / steps;
  state.counters["isolated_us"] = 1e6 * isolated / steps;
  state.counters["overhead_us"] = 1e6 * (isolated - local) / steps;
}
BENCHMARK(IsolationOverhead)->Unit(benchmark::kMillisecond)->MinTime(2.0);

#ifdef MECHSIM_SCENARIO_DIR
void Rus6PlantIsolation(benchmark::State& state) {
  Scenario scenario = loadScenario(std::string(MECHSIM_SCENARIO_DIR) + "/rus6_tracking.yaml");
  applyStop(scenario, "0.5");
  Scenario plantIsolated = scenario;
  for (auto& c : plantIsolated.components)
    if (c.name == "plant") c.isolation = Isolation::process;
  double local = 0.0, isolated = 0.0;
  for (auto _ : state) {
    local += runSeconds(scenario, {});
    isolated += runSeconds(plantIsolated, {});
  }
  const double steps = static_cast<double>(state.iterations()) * 500;
  state.counters["in_process_us"] = 1e6 * local / steps;
  state.counters["isolated_us"] = 1e6 * isolated / steps;
  state.counters["ratio"] = isolated / local;
}
BENCHMARK(Rus6PlantIsolation)->Unit(benchmark::kMillisecond)->MinTime(3.0);
#endif

}  // namespace
