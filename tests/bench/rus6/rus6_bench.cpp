// rus6 benchmarks: IK per call, inverse dynamics per call for the thesis 78×78 system and the
// production path, and the real-time factor of the closed-loop tracking scenario.
#include <benchmark/benchmark.h>

#include <chrono>

#include "mechsim/rus6/inverse_dynamics.hpp"
#include "mechsim/rus6/thesis_dynamics.hpp"
#include "mechsim/rus6/thesis_trajectory.hpp"

#ifdef RUS6_TRACKING_SCENARIO
#include "mechsim/host/diagram.hpp"
#include "mechsim/host/master.hpp"
#include "mechsim/host/result_sink.hpp"
#endif

namespace {

using namespace mechsim::rus6;

const Model& model() {
  static const Model m(parameterSet("default"));
  return m;
}

const PlatformMotion& motion() {
  static const PlatformMotion m = platformMotion(thesisTrajectory().at(4.5));
  return m;
}

IkSolution solved() {
  IkSolution ik;
  inverseKinematics(model(), motion(), assemblyBranch(AssemblyMode::A), IkLevel::acceleration, ik);
  return ik;
}

void BM_InverseKinematicsAllJoints(benchmark::State& state) {
  IkSolution ik;
  for (auto _ : state) {
    inverseKinematics(model(), motion(), assemblyBranch(AssemblyMode::A), IkLevel::acceleration, ik);
    benchmark::DoNotOptimize(ik.legs[5].sJoint.accelerations);
  }
}
BENCHMARK(BM_InverseKinematicsAllJoints);

void BM_InverseDynamicsProduction(benchmark::State& state) {
  const IkSolution ik = solved();
  DynamicsResult r;
  for (auto _ : state) {
    inverseDynamics(model(), ik, {}, r);
    benchmark::DoNotOptimize(r.tau);
  }
}
BENCHMARK(BM_InverseDynamicsProduction);

void BM_InverseDynamicsThesis78(benchmark::State& state) {
  const IkSolution ik = solved();
  ThesisDynamics thesis;
  DynamicsResult r;
  for (auto _ : state) {
    thesis.solve(model(), ik, {}, r);
    benchmark::DoNotOptimize(r.tau);
  }
}
BENCHMARK(BM_InverseDynamicsThesis78);

#ifdef RUS6_TRACKING_SCENARIO
class NullSink final : public mechsim::host::ResultSink {
 public:
  void begin(const std::vector<std::string>&) override {}
  void row(double, const std::vector<double>&) override {}
};

// 10 s of simulated time at a 1 ms step: real-time factor = simulated / wall time (> 1 is faster).
void BM_TrackingScenarioRealTimeFactor(benchmark::State& state) {
  const auto scenario = mechsim::host::loadScenario(RUS6_TRACKING_SCENARIO);
  const mechsim::host::PluginRegistry plugins(mechsim::host::PluginRegistry::defaultSearchPath());
  double wall = 0;
  for (auto _ : state) {
    auto diagram = mechsim::host::Diagram::build(scenario, plugins);
    NullSink sink;
    mechsim::host::RunOptions options;
    options.threads = static_cast<unsigned>(state.range(0));
    const auto start = std::chrono::steady_clock::now();
    mechsim::host::runDiagram(diagram, sink, options);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  state.counters["real_time_factor"] = 10.0 * static_cast<double>(state.iterations()) / wall;
}
BENCHMARK(BM_TrackingScenarioRealTimeFactor)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1);
#endif

}  // namespace
