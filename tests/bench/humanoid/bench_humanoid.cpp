// Humanoid benchmarks: inverse dynamics per call (NOC as the thesis, recursive Newton–Euler), the
// closed-form leg IK per call (position, velocity and acceleration of both legs), and the real-time
// factor of scenarios/humanoid_walk.yaml (1 ms step, 1 s simulated; the counter `rtf` is simulated
// time over wall time).
#include <benchmark/benchmark.h>

#include <chrono>
#include <random>

#include "humanoid_test_util.hpp"
#include "mechsim/host/diagram.hpp"
#include "mechsim/host/master.hpp"
#include "mechsim/host/plugin_loader.hpp"
#include "mechsim/host/result_sink.hpp"
#include "mechsim/host/scenario.hpp"
#include "mechsim/humanoid/inverse_dynamics.hpp"

namespace {

using namespace mechsim;

struct State {
  Eigen::VectorXd q, v, a;
};

State randomState() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s{test::randomHumanoidState(rng), Eigen::VectorXd(humanoid::kNv), Eigen::VectorXd(humanoid::kNv)};
  for (int i = 0; i < humanoid::kNv; ++i) {
    s.v[i] = u(rng);
    s.a[i] = u(rng);
  }
  return s;
}

void inverseDynamics(benchmark::State& state, humanoid::IdMethod method) {
  const humanoid::HumanoidModel model;
  humanoid::HumanoidInverseDynamics id(model, method);
  const State s = randomState();
  const bool stance[2] = {true, false};
  humanoid::InverseDynamicsResult r;
  for (auto _ : state) {
    id.compute(s.q, s.v, s.a, stance, r);
    benchmark::DoNotOptimize(r.tau.data());
  }
}
void BM_HumanoidInverseDynamicsNoc(benchmark::State& state) { inverseDynamics(state, humanoid::IdMethod::noc); }
void BM_HumanoidInverseDynamicsRnea(benchmark::State& state) { inverseDynamics(state, humanoid::IdMethod::rnea); }
BENCHMARK(BM_HumanoidInverseDynamicsNoc);
BENCHMARK(BM_HumanoidInverseDynamicsRnea);

void BM_HumanoidLegIk(benchmark::State& state) {
  const humanoid::HumanoidModel model;
  humanoid::LegIk ik(model);
  core::TreeData d(model.tree());
  const State s = randomState();
  const humanoid::IkTarget target = test::targetFromState(model, d, s.q, s.v, s.a);
  Eigen::VectorXd q, v, a;
  for (auto _ : state) {
    ik.solve(target, humanoid::IkLevel::acceleration, q, v, a);
    benchmark::DoNotOptimize(a.data());
  }
}
BENCHMARK(BM_HumanoidLegIk);

class NullSink final : public host::ResultSink {
 public:
  void begin(const std::vector<std::string>&) override {}
  void row(double, const std::vector<double>&) override {}
};

void BM_HumanoidWalkScenarioRealTimeFactor(benchmark::State& state) {
  const host::PluginRegistry plugins({std::filesystem::path(MECHSIM_BUILD_PLUGIN_DIR)});
  const host::Scenario scenario =
      host::loadScenario(std::filesystem::path(MECHSIM_SOURCE_DIR) / "scenarios" / "humanoid_walk.yaml");
  const double simulated = scenario.experiment.stop - scenario.experiment.start;
  double wall = 0.0;
  for (auto _ : state) {
    host::Diagram d = host::Diagram::build(scenario, plugins);
    NullSink sink;
    const auto t0 = std::chrono::steady_clock::now();
    host::runDiagram(d, sink, {1, {}, {}});
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  state.counters["rtf"] = simulated * static_cast<double>(state.iterations()) / wall;
}
BENCHMARK(BM_HumanoidWalkScenarioRealTimeFactor)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
