// Real-time factor of every shipped plant scenario (1 ms communication step, the whole horizon, one
// thread) through the host, with the plants' IDA counters per communication step as counters
// (solver.* locals: steps, residual and Jacobian evaluations, LU factorisations, Newton iterations,
// failures, re-initialisations). rtf = simulated time / wall time (> 1 is faster than real time).
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <initializer_list>

#include "mechsim/host/diagram.hpp"
#include "mechsim/host/master.hpp"
#include "mechsim/host/result_sink.hpp"
#include "mechsim/host/scenario.hpp"
#include "mechsim/host/solver_summary.hpp"

namespace {

namespace host = mechsim::host;

// `overrides` as `mechsim run --set`.
void runScenario(benchmark::State& state, const char* file, std::initializer_list<const char*> overrides = {}) {
  static const host::PluginRegistry plugins({std::filesystem::path(MECHSIM_BUILD_PLUGIN_DIR)});
  host::Scenario scenario = host::loadScenario(std::filesystem::path(MECHSIM_SOURCE_DIR) / "scenarios" / file);
  for (const char* o : overrides) host::applyOverride(scenario, o);
  const double simulated = scenario.experiment.stop - scenario.experiment.start;
  double wall = 0.0;
  for (auto _ : state) {
    host::Diagram d = host::Diagram::build(scenario, plugins);
    host::DiscardSink sink;
    host::RunOptions options;
    options.threads = 1;
    const auto t0 = std::chrono::steady_clock::now();
    host::runDiagram(d, sink, options);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (const host::SolverCounters& c : host::solverCounters(d))
      for (const auto& [name, perStep] : c.perStep) state.counters[c.component + "." + name] = perStep;
  }
  state.counters["rtf"] = simulated * static_cast<double>(state.iterations()) / wall;
}

void BM_Rus6Tracking(benchmark::State& state) { runScenario(state, "rus6_tracking.yaml"); }
// The same with IDA's default Jacobian-reuse threshold (0.25), side by side with the plant's 0.9.
void BM_Rus6TrackingIdaDefaultReuse(benchmark::State& state) {
  runScenario(state, "rus6_tracking.yaml", {"plant.jacobian_reuse=0.25"});
}
void BM_Rrrur3Trocar(benchmark::State& state) { runScenario(state, "rrrur3_trocar.yaml"); }
void BM_Rrrur3StaticHold(benchmark::State& state) { runScenario(state, "rrrur3_static_hold.yaml"); }
void BM_HumanoidWalk(benchmark::State& state) { runScenario(state, "humanoid_walk.yaml"); }
BENCHMARK(BM_Rus6Tracking)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_Rus6TrackingIdaDefaultReuse)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_Rrrur3Trocar)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_Rrrur3StaticHold)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_HumanoidWalk)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);

}  // namespace
