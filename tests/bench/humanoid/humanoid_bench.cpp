// Humanoid benchmarks: inverse dynamics per call (NOC as the thesis, recursive Newton–Euler) and the
// closed-form leg IK per call (position, velocity and acceleration of both legs). The walk
// scenario's real-time factor is in tests/bench/realtime.
#include <benchmark/benchmark.h>

#include <random>

#include "humanoid_test_util.hpp"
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

}  // namespace

BENCHMARK_MAIN();
