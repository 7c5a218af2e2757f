// rus6 benchmarks: IK per call, inverse dynamics per call for the thesis 78×78 system and the
// production path. The tracking scenario's real-time factor is in tests/bench/realtime.
#include <benchmark/benchmark.h>

#include "mechsim/rus6/inverse_dynamics.hpp"
#include "mechsim/rus6/thesis_dynamics.hpp"
#include "mechsim/rus6/thesis_trajectory.hpp"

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

}  // namespace
