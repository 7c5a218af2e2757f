// rrrur3 per-call costs; the scenarios' real-time factors are in tests/bench/realtime.
#include <benchmark/benchmark.h>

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

}  // namespace
