// The reference chain (30 revolute joints) in mechsim, RBDL and Pinocchio side by side: RNEA, CRBA
// and ABA of all three in one run, each library's models built from the same KinematicTree. Before
// timing, checks that the three compute the same torques, mass matrix and accelerations (to 1e-10
// relative) and refuses to run otherwise. Built only with MECHSIM_ANCHORS_PREFIX (see
// tests/bench/humanoid/CMakeLists.txt); Pinocchio is timed in both of its frame conventions.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <rbdl/rbdl.h>

#include "mechsim/core/aba.hpp"
#include "mechsim/core/crba.hpp"
#include "mechsim/core/rnea.hpp"
#include "reference_chain.hpp"

namespace {

using namespace mechsim;

void requireCoordinateAxisRevolute(const core::KinematicTree& tree, int i) {
  if (tree.body(i).joint != core::JointType::revolute || tree.axisIndex(i) < 0)
    throw std::invalid_argument("anchor models: body '" + tree.body(i).name +
                                "' is not a revolute joint about a coordinate axis");
}

RigidBodyDynamics::Model rbdlModel(const core::KinematicTree& tree) {
  namespace R = RigidBodyDynamics;
  R::Model m;
  m.gravity = tree.gravity();
  const R::JointType types[3] = {R::JointTypeRevoluteX, R::JointTypeRevoluteY, R::JointTypeRevoluteZ};
  for (int i = 0; i < tree.bodyCount(); ++i) {
    requireCoordinateAxisRevolute(tree, i);
    const core::TreeBody& b = tree.body(i);
    // RBDL numbers bodies from 1 (0 is the world); ours are in insertion order from 0.
    m.AddBody(static_cast<unsigned>(b.parent + 1),
              R::Math::SpatialTransform(b.jointRotation.transpose(), b.jointOrigin),
              R::Joint(types[tree.axisIndex(i)]),
              R::Body(b.inertia.mass, R::Math::Vector3d(b.inertia.com), R::Math::Matrix3d(b.inertia.inertia)), b.name);
  }
  return m;
}

pinocchio::Model pinocchioModel(const core::KinematicTree& tree) {
  pinocchio::Model m;
  m.gravity.linear(tree.gravity());
  for (int i = 0; i < tree.bodyCount(); ++i) {
    requireCoordinateAxisRevolute(tree, i);
    const core::TreeBody& b = tree.body(i);
    const pinocchio::SE3 placement(b.jointRotation, b.jointOrigin);
    const auto parent = static_cast<pinocchio::JointIndex>(b.parent + 1);  // joint 0 is the universe
    pinocchio::JointIndex j = 0;
    switch (tree.axisIndex(i)) {
      case 0: j = m.addJoint(parent, pinocchio::JointModelRX(), placement, b.jointName); break;
      case 1: j = m.addJoint(parent, pinocchio::JointModelRY(), placement, b.jointName); break;
      default: j = m.addJoint(parent, pinocchio::JointModelRZ(), placement, b.jointName); break;
    }
    m.appendBodyToJoint(j, pinocchio::Inertia(b.inertia.mass, b.inertia.com, b.inertia.inertia));
  }
  return m;
}

// One reference chain in all three libraries, with the state and the torques that produce it.
struct Anchors {
  core::KinematicTree tree = test::referenceChain();
  core::TreeData data{tree};
  test::ReferenceChainState s = test::referenceChainState();
  Eigen::VectorXd tau = core::rnea(tree, data, s.q, s.v, s.a);
  RigidBodyDynamics::Model rbdl = rbdlModel(tree);
  Eigen::VectorXd rbdlOut = Eigen::VectorXd::Zero(tree.nv());
  Eigen::MatrixXd rbdlM = Eigen::MatrixXd::Zero(tree.nv(), tree.nv());
  pinocchio::Model pin = pinocchioModel(tree);
  pinocchio::Data pinData{pin};
};

Anchors& anchors() {
  static Anchors a;
  return a;
}

double relative(const Eigen::MatrixXd& x, const Eigen::MatrixXd& ref) {
  return (x - ref).cwiseAbs().maxCoeff() / std::max(1.0, ref.cwiseAbs().maxCoeff());
}

// Same computation in all three: the largest relative difference to mechsim's results.
bool checkAgreement() {
  Anchors& A = anchors();
  namespace R = RigidBodyDynamics;
  const Eigen::MatrixXd M = core::crba(A.tree, A.data, A.s.q);
  const Eigen::VectorXd ddq = core::aba(A.tree, A.data, A.s.q, A.s.v, A.tau);
  R::InverseDynamics(A.rbdl, A.s.q, A.s.v, A.s.a, A.rbdlOut);
  const double rbdlTau = relative(A.rbdlOut, A.tau);
  R::CompositeRigidBodyAlgorithm(A.rbdl, A.s.q, A.rbdlM);
  const double rbdlM = relative(A.rbdlM, M);
  R::ForwardDynamics(A.rbdl, A.s.q, A.s.v, A.tau, A.rbdlOut);
  const double rbdlA = relative(A.rbdlOut, ddq);
  const double pinTau = relative(pinocchio::rnea(A.pin, A.pinData, A.s.q, A.s.v, A.s.a), A.tau);
  // Pinocchio fills the upper triangle of M only.
  pinocchio::crba(A.pin, A.pinData, A.s.q);
  const Eigen::MatrixXd pinUpper = A.pinData.M.triangularView<Eigen::Upper>();
  const double pinM = relative(pinUpper, M.triangularView<Eigen::Upper>());
  const double pinA = relative(pinocchio::aba(A.pin, A.pinData, A.s.q, A.s.v, A.tau), ddq);
  std::printf("agreement with mechsim (max relative difference): RNEA torques RBDL %.2g, Pinocchio %.2g; "
              "CRBA M RBDL %.2g, Pinocchio %.2g; ABA accelerations RBDL %.2g, Pinocchio %.2g\n",
              rbdlTau, pinTau, rbdlM, pinM, rbdlA, pinA);
  // Round-off of O(100) sums in different orders; ABA on cond(M) = 3e6 spreads to ~1e-12.
  const double worst = std::max({rbdlTau, pinTau, rbdlM, pinM, rbdlA, pinA});
  return worst < 1e-10;
}

void BM_Rnea_mechsim(benchmark::State& state) {
  Anchors& A = anchors();
  for (auto _ : state) benchmark::DoNotOptimize(core::rnea(A.tree, A.data, A.s.q, A.s.v, A.s.a).data());
}
void BM_Rnea_RBDL(benchmark::State& state) {
  Anchors& A = anchors();
  for (auto _ : state) {
    RigidBodyDynamics::InverseDynamics(A.rbdl, A.s.q, A.s.v, A.s.a, A.rbdlOut);
    benchmark::DoNotOptimize(A.rbdlOut.data());
  }
}
void BM_Rnea_Pinocchio(benchmark::State& state) {
  Anchors& A = anchors();
  for (auto _ : state) benchmark::DoNotOptimize(pinocchio::rnea(A.pin, A.pinData, A.s.q, A.s.v, A.s.a).data());
}

void BM_Crba_mechsim(benchmark::State& state) {
  Anchors& A = anchors();
  for (auto _ : state) benchmark::DoNotOptimize(core::crba(A.tree, A.data, A.s.q).data());
}
void BM_Crba_RBDL(benchmark::State& state) {
  Anchors& A = anchors();
  for (auto _ : state) {
    RigidBodyDynamics::CompositeRigidBodyAlgorithm(A.rbdl, A.s.q, A.rbdlM);  // with its kinematics
    benchmark::DoNotOptimize(A.rbdlM.data());
  }
}
void BM_Crba_Pinocchio(benchmark::State& state) {
  Anchors& A = anchors();
  const auto convention = state.range(0) ? pinocchio::Convention::WORLD : pinocchio::Convention::LOCAL;
  for (auto _ : state) benchmark::DoNotOptimize(pinocchio::crba(A.pin, A.pinData, A.s.q, convention).data());
}

void BM_Aba_mechsim(benchmark::State& state) {
  Anchors& A = anchors();
  for (auto _ : state) benchmark::DoNotOptimize(core::aba(A.tree, A.data, A.s.q, A.s.v, A.tau).data());
}
void BM_Aba_RBDL(benchmark::State& state) {
  Anchors& A = anchors();
  for (auto _ : state) {
    RigidBodyDynamics::ForwardDynamics(A.rbdl, A.s.q, A.s.v, A.tau, A.rbdlOut);
    benchmark::DoNotOptimize(A.rbdlOut.data());
  }
}
void BM_Aba_Pinocchio(benchmark::State& state) {
  Anchors& A = anchors();
  const auto convention = state.range(0) ? pinocchio::Convention::WORLD : pinocchio::Convention::LOCAL;
  for (auto _ : state)
    benchmark::DoNotOptimize(pinocchio::aba(A.pin, A.pinData, A.s.q, A.s.v, A.tau, convention).data());
}

BENCHMARK(BM_Rnea_mechsim);
BENCHMARK(BM_Rnea_RBDL);
BENCHMARK(BM_Rnea_Pinocchio);
BENCHMARK(BM_Crba_mechsim);
BENCHMARK(BM_Crba_RBDL);
BENCHMARK(BM_Crba_Pinocchio)->ArgName("world")->Arg(0)->Arg(1);
BENCHMARK(BM_Aba_mechsim);
BENCHMARK(BM_Aba_RBDL);
BENCHMARK(BM_Aba_Pinocchio)->ArgName("world")->Arg(0)->Arg(1);

}  // namespace

int main(int argc, char** argv) {
  if (!checkAgreement()) {
    std::fprintf(stderr, "core_anchors_bench: the libraries disagree by more than 1e-10; not timing\n");
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
