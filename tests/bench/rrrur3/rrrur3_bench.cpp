// rrrur3 per-call costs and the closed-loop real-time factor (issue 4, "Benchmarks").
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "mechsim/host/diagram.hpp"
#include "mechsim/host/master.hpp"
#include "mechsim/host/plugin_loader.hpp"
#include "mechsim/host/scenario.hpp"
#include "mechsim/rrrur3/forward_dynamics.hpp"
#include "mechsim/rrrur3/inverse_dynamics.hpp"
#include "mechsim/rrrur3/reduced_statics.hpp"
#include "mechsim/rrrur3/thesis_trajectory.hpp"

namespace {

using namespace mechsim::rrrur3;

struct Sample {
  Model model{Parameters::thesis()};
  PlatformMotion motion = platformMotion(thesisTrajectory().at(1.7));
  JointVector q = inverseKinematics(model, motion.pose);
  JointVector qd = velocityIk(model, q, motion.twist());
  JointVector qdd = accelerationIk(model, q, qd, motion.accelerations());
};

const Sample& sample() {
  static const Sample s;
  return s;
}

void IkDefaultBranch(benchmark::State& state) {  // position, velocity and acceleration IK
  const Sample& s = sample();
  for (auto _ : state) {
    const JointVector q = inverseKinematics(s.model, s.motion.pose);
    const JointVector qd = velocityIk(s.model, q, s.motion.twist());
    benchmark::DoNotOptimize(accelerationIk(s.model, q, qd, s.motion.accelerations()));
  }
}
BENCHMARK(IkDefaultBranch);

void IkPositionDefaultBranch(benchmark::State& state) {
  const Sample& s = sample();
  for (auto _ : state) benchmark::DoNotOptimize(inverseKinematics(s.model, s.motion.pose));
}
BENCHMARK(IkPositionDefaultBranch);

void IkAllBranches(benchmark::State& state) {  // every real solution of the three chains
  const Sample& s = sample();
  for (auto _ : state)
    for (int i = 0; i < kChains; ++i) benchmark::DoNotOptimize(solveChainAll(s.model, i, s.motion.pose));
}
BENCHMARK(IkAllBranches);

void Statics78(benchmark::State& state) {
  const Sample& s = sample();
  NewtonEulerSolver solver;
  for (auto _ : state) benchmark::DoNotOptimize(statics(s.model, solver, s.q, thesisExternalLoad()).tau);
}
BENCHMARK(Statics78);

void InverseDynamics78(benchmark::State& state) {
  const Sample& s = sample();
  NewtonEulerSolver solver;
  for (auto _ : state) benchmark::DoNotOptimize(inverseDynamics(s.model, solver, s.q, s.qd, s.qdd, thesisExternalLoad()).tau);
}
BENCHMARK(InverseDynamics78);

void InverseDynamicsReduced(benchmark::State& state) {
  const Sample& s = sample();
  for (auto _ : state) benchmark::DoNotOptimize(solveReduced(computeLoads(s.model, s.q, s.qd, s.qdd, thesisExternalLoad())).tau);
}
BENCHMARK(InverseDynamicsReduced);

void InverseDynamicsMultiplier(benchmark::State& state) {
  const Sample& s = sample();
  const OpenChainDynamics chains(s.model);
  for (auto _ : state)
    benchmark::DoNotOptimize(solveMultiplierForm(s.model, chains, s.q, s.qd, s.qdd, thesisExternalLoad()).tau);
}
BENCHMARK(InverseDynamicsMultiplier);

void ForwardAccelerations(benchmark::State& state) {
  const Sample& s = sample();
  ClosedLoopSystem system(s.model);
  NewtonEulerSolver solver;
  const Vector6d tau = inverseDynamics(s.model, solver, s.q, s.qd, s.qdd, thesisExternalLoad()).tau;
  for (auto _ : state) benchmark::DoNotOptimize(forwardAccelerations(s.model, system, s.q, s.qd, tau));
}
BENCHMARK(ForwardAccelerations);

// The trocar scenario (5 s of simulated time at 1 ms): counter rt_factor = simulated / wall time.
void TrocarScenarioRealTimeFactor(benchmark::State& state) {
  namespace fs = std::filesystem;
  static const mechsim::host::PluginRegistry plugins({fs::path(MECHSIM_BUILD_PLUGIN_DIR)});
  const auto scenario = mechsim::host::loadScenario(fs::path(MECHSIM_SOURCE_DIR) / "scenarios" / "rrrur3_trocar.yaml");
  class Discard final : public mechsim::host::ResultSink {
    void begin(const std::vector<std::string>&) override {}
    void row(double, const std::vector<double>&) override {}
  } sink;
  double wall = 0.0;
  for (auto _ : state) {
    mechsim::host::Diagram d = mechsim::host::Diagram::build(scenario, plugins);
    const auto t0 = std::chrono::steady_clock::now();
    mechsim::host::runDiagram(d, sink, {1, {}, {}});
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  state.counters["rt_factor"] = 5.0 * static_cast<double>(state.iterations()) / wall;
}
BENCHMARK(TrocarScenarioRealTimeFactor)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
