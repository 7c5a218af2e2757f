// Real-time factor of every shipped plant scenario (1 ms communication step, the whole horizon, one
// thread) through the host, with the plants' IDA counters per communication step as counters
// (solver.* locals: steps, residual and Jacobian evaluations, LU factorisations, Newton iterations,
// failures, re-initialisations). rtf = simulated time / wall time (> 1 is faster than real time);
// rtf_cpu = simulated time / CPU time of the running thread, the figure an idle machine would give
// on these shared VMs, where a busy neighbour stretches wall time but not the thread's CPU time.
// The tolerance tables run a scenario at several plant tolerances and report, beside rtf and the
// IDA steps, the largest deviation of the recorded plant positions (joint angles in rad, platform
// or pelvis coordinates in m) from a run at tight tolerances.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "mechsim/host/diagram.hpp"
#include "mechsim/host/master.hpp"
#include "mechsim/host/result_sink.hpp"
#include "mechsim/host/scenario.hpp"
#include "mechsim/host/solver_summary.hpp"

namespace {

namespace host = mechsim::host;

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// `overrides` as `mechsim run --set`.
void runScenario(benchmark::State& state, const char* file, std::initializer_list<const char*> overrides = {}) {
  static const host::PluginRegistry plugins({std::filesystem::path(MECHSIM_BUILD_PLUGIN_DIR)});
  host::Scenario scenario = host::loadScenario(std::filesystem::path(MECHSIM_SOURCE_DIR) / "scenarios" / file);
  for (const char* o : overrides) host::applyOverride(scenario, o);
  const double simulated = scenario.experiment.stop - scenario.experiment.start;
  double wall = 0.0, cpu = 0.0;
  for (auto _ : state) {
    host::Diagram d = host::Diagram::build(scenario, plugins);
    host::DiscardSink sink;
    host::RunOptions options;
    options.threads = 1;
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = threadCpuSeconds();
    host::runDiagram(d, sink, options);
    cpu += threadCpuSeconds() - c0;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (const host::SolverCounters& c : host::solverCounters(d))
      for (const auto& [name, perStep] : c.perStep) state.counters[c.component + "." + name] = perStep;
  }
  state.counters["rtf"] = simulated * static_cast<double>(state.iterations()) / wall;
  state.counters["rtf_cpu"] = simulated * static_cast<double>(state.iterations()) / cpu;
}

// Keeps the rows of the recorded plant positions: columns "plant.* [rad]" and "plant.* [m]".
class PositionSink final : public host::ResultSink {
 public:
  void begin(const std::vector<std::string>& labels) override {
    for (std::size_t i = 0; i < labels.size(); ++i) {
      const std::string& l = labels[i];
      if (l.rfind("plant.", 0) == 0 && (l.find(" [rad]") != std::string::npos || l.find(" [m]") != std::string::npos))
        columns_.push_back(i);
    }
  }
  void row(double, const std::vector<double>& values) override {
    std::vector<double> r;
    for (std::size_t i : columns_) r.push_back(values[i]);
    rows.push_back(std::move(r));
  }
  std::vector<std::vector<double>> rows;

 private:
  std::vector<std::size_t> columns_;
};

PositionSink runPositions(const char* file, const std::vector<std::string>& overrides, double* wall = nullptr,
                          double* cpu = nullptr) {
  static const host::PluginRegistry plugins({std::filesystem::path(MECHSIM_BUILD_PLUGIN_DIR)});
  host::Scenario scenario = host::loadScenario(std::filesystem::path(MECHSIM_SOURCE_DIR) / "scenarios" / file);
  for (const std::string& o : overrides) host::applyOverride(scenario, o);
  host::Diagram d = host::Diagram::build(scenario, plugins);
  PositionSink sink;
  host::RunOptions options;
  options.threads = 1;
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = threadCpuSeconds();
  host::runDiagram(d, sink, options);
  if (cpu) *cpu = threadCpuSeconds() - c0;
  if (wall) *wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const host::SolverCounters& c : host::solverCounters(d))
    for (const auto& [name, perStep] : c.perStep)
      if (name == "steps") sink.rows.push_back({perStep});  // last row: IDA steps per communication step
  return sink;
}

// rtol = 10^-range(0), atol = rtol · atolPerRtol (`rtolKey`, `atolKey`; no atol key: rtol only),
// against the same scenario at rtol 1e-10 (and its atol), NaN-free positions only.
void toleranceRow(benchmark::State& state, const char* file, const char* rtolKey, const char* atolKey,
                  double atolPerRtol = 0.0) {
  const auto setting = [](const char* key, double value) {
    std::ostringstream os;
    os << key << '=' << value;  // "1e-10", not std::to_string's "0.000000"
    return os.str();
  };
  const auto withTolerance = [&](double rtol) {
    std::vector<std::string> o = {setting(rtolKey, rtol)};
    if (atolKey) o.push_back(setting(atolKey, rtol * atolPerRtol));
    return o;
  };
  static std::map<std::string, PositionSink> references;
  if (!references.count(file)) references.emplace(file, runPositions(file, withTolerance(1e-10)));
  const PositionSink& reference = references.at(file);
  const double rtol = std::pow(10.0, -static_cast<double>(state.range(0)));
  double wall = 0.0, cpu = 0.0, deviation = 0.0, steps = 0.0, simulated = 0.0;
  for (auto _ : state) {
    const PositionSink run = runPositions(file, withTolerance(rtol), &wall, &cpu);
    steps = run.rows.back()[0];
    for (std::size_t k = 0; k + 1 < run.rows.size(); ++k)
      for (std::size_t j = 0; j < run.rows[k].size(); ++j)
        if (std::isfinite(run.rows[k][j]) && std::isfinite(reference.rows[k][j]))
          deviation = std::max(deviation, std::abs(run.rows[k][j] - reference.rows[k][j]));
    simulated = 1e-3 * static_cast<double>(run.rows.size() - 2);  // rows at 1 ms, t0 included
  }
  state.counters["rtol"] = rtol;
  state.counters["max_position_deviation"] = deviation;
  state.counters["ida_steps_per_step"] = steps;
  state.counters["rtf"] = simulated / wall;
  state.counters["rtf_cpu"] = simulated / cpu;
}

void BM_Rus6Tracking(benchmark::State& state) { runScenario(state, "rus6_tracking.yaml"); }
// The same with IDA's default Jacobian-reuse threshold (0.25), side by side with the plant's 0.9.
void BM_Rus6TrackingIdaDefaultReuse(benchmark::State& state) {
  runScenario(state, "rus6_tracking.yaml", {"plant.jacobian_reuse=0.25"});
}
void BM_Rrrur3Trocar(benchmark::State& state) { runScenario(state, "rrrur3_trocar.yaml"); }
void BM_Rrrur3StaticHold(benchmark::State& state) { runScenario(state, "rrrur3_static_hold.yaml"); }
void BM_HumanoidWalk(benchmark::State& state) { runScenario(state, "humanoid_walk.yaml"); }
void BM_HumanoidWalkTolerance(benchmark::State& state) {
  toleranceRow(state, "humanoid_walk.yaml", "plant.fd.rtol", "plant.fd.atol", 1.0);  // atol = rtol, as the default
}
void BM_Rus6TrackingTolerance(benchmark::State& state) { toleranceRow(state, "rus6_tracking.yaml", "plant.rtol", nullptr); }
BENCHMARK(BM_HumanoidWalkTolerance)->DenseRange(4, 8)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Rus6TrackingTolerance)->DenseRange(4, 8)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Rus6Tracking)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_Rus6TrackingIdaDefaultReuse)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_Rrrur3Trocar)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_Rrrur3StaticHold)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_HumanoidWalk)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);

}  // namespace
