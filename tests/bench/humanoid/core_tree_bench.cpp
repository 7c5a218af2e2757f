// Core tree algorithms on the reference chain (30 revolute joints): recursive Newton–Euler,
// composite-rigid-body mass matrix, articulated-body forward dynamics and forward dynamics by
// CRBA + Cholesky. Prints the reference torques at full precision first, so anyone can compare
// them with another library (core_anchors_bench does, with RBDL and Pinocchio).
#include <benchmark/benchmark.h>

#include <cstdio>

#include "mechsim/core/aba.hpp"
#include "mechsim/core/crba.hpp"
#include "mechsim/core/rnea.hpp"
#include "mechsim/core/tree_forward_dynamics.hpp"
#include "reference_chain.hpp"

namespace {

using namespace mechsim;

void BM_RneaReferenceChain(benchmark::State& state) {
  const core::KinematicTree tree = test::referenceChain();
  core::TreeData data(tree);
  const auto s = test::referenceChainState();
  for (auto _ : state) benchmark::DoNotOptimize(core::rnea(tree, data, s.q, s.v, s.a).data());
}
BENCHMARK(BM_RneaReferenceChain);

void BM_CrbaReferenceChain(benchmark::State& state) {
  const core::KinematicTree tree = test::referenceChain();
  core::TreeData data(tree);
  const auto s = test::referenceChainState();
  for (auto _ : state) benchmark::DoNotOptimize(core::crba(tree, data, s.q).data());
}
BENCHMARK(BM_CrbaReferenceChain);

void BM_AbaReferenceChain(benchmark::State& state) {
  const core::KinematicTree tree = test::referenceChain();
  core::TreeData data(tree);
  const auto s = test::referenceChainState();
  const Eigen::VectorXd tau = core::rnea(tree, data, s.q, s.v, s.a);
  for (auto _ : state) benchmark::DoNotOptimize(core::aba(tree, data, s.q, s.v, tau).data());
}
BENCHMARK(BM_AbaReferenceChain);

void BM_ForwardDynamicsReferenceChain(benchmark::State& state) {
  const core::KinematicTree tree = test::referenceChain();
  core::TreeData data(tree);
  core::ForwardDynamicsWorkspace work(tree);
  const auto s = test::referenceChainState();
  const Eigen::VectorXd tau = core::rnea(tree, data, s.q, s.v, s.a);
  Eigen::VectorXd a(tree.nv());
  for (auto _ : state) {
    core::forwardDynamics(tree, data, work, s.q, s.v, tau, a);
    benchmark::DoNotOptimize(a.data());
  }
}
BENCHMARK(BM_ForwardDynamicsReferenceChain);

}  // namespace

int main(int argc, char** argv) {
  {
    const core::KinematicTree tree = test::referenceChain();
    core::TreeData data(tree);
    const auto s = test::referenceChainState();
    const Eigen::VectorXd tau = core::rnea(tree, data, s.q, s.v, s.a);
    core::ForwardDynamicsWorkspace work(tree);
    Eigen::VectorXd a(tree.nv());
    core::forwardDynamics(tree, data, work, s.q, s.v, tau, a);
    std::printf("reference chain (30 revolute joints): RNEA torques [N.m]\n");
    for (int i = 0; i < tree.nv(); ++i) std::printf("tau[%2d] = %.17g\n", i, tau[i]);
    std::printf("round trips: max |a - a_ref| = %.3g (CRBA + Cholesky), %.3g (ABA) rad/s^2\n",
                (a - s.a).cwiseAbs().maxCoeff(), (core::aba(tree, data, s.q, s.v, tau) - s.a).cwiseAbs().maxCoeff());
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
