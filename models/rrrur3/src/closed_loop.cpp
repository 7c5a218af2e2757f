#include "mechsim/rrrur3/closed_loop.hpp"

#include <Eigen/LU>

#include "mechsim/rrrur3/errors.hpp"

namespace mechsim::rrrur3 {

namespace {
Eigen::Vector3d vee(const Eigen::Matrix3d& S) { return {S(2, 1), S(0, 2), S(1, 0)}; }
}  // namespace

std::array<ChainFrames, kChains> allFrames(const Model& model, const JointVector& q) {
  std::array<ChainFrames, kChains> frames;
  for (int i = 0; i < kChains; ++i) frames[i] = chainFrames(model.chain[i], q.segment<6>(6 * i));
  return frames;
}

ClosureVector closureResidual(const std::array<ChainFrames, kChains>& f) {
  ClosureVector phi;
  for (int k = 1; k < kChains; ++k) {
    const Eigen::Matrix3d D = f[k].R17 * f[0].R17.transpose();
    phi.segment<3>(6 * (k - 1)) = f[k].P - f[0].P;
    phi.segment<3>(6 * (k - 1) + 3) = 0.5 * vee(D - D.transpose());
  }
  return phi;
}

ClosureJacobian closureJacobian(const std::array<ChainFrames, kChains>& f) {
  ClosureJacobian G = ClosureJacobian::Zero();
  const Matrix6d J1 = chainJacobian(f[0]);
  for (int k = 1; k < kChains; ++k) {
    G.block<6, 6>(6 * (k - 1), 0) = -J1;
    G.block<6, 6>(6 * (k - 1), 6 * k) = chainJacobian(f[k]);
  }
  return G;
}

ClosureVector closureBias(const std::array<ChainFrames, kChains>& f, const JointVector& qd) {
  const Vector6d b1 = chainBiasAcceleration(f[0], qd.segment<6>(0));
  ClosureVector gamma;
  for (int k = 1; k < kChains; ++k)
    gamma.segment<6>(6 * (k - 1)) = chainBiasAcceleration(f[k], qd.segment<6>(6 * k)) - b1;
  return gamma;
}

JointVector openChainInverseDynamics(const OpenChainDynamics& chains, const std::array<ChainFrames, kChains>& frames,
                                     const JointVector& q, const JointVector& qd, const JointVector& qdd,
                                     const Vector6d& fe) {
  JointVector id;
  for (int i = 0; i < kChains; ++i)
    id.segment<6>(6 * i) = chains.inverseDynamics(i, frames[i], q.segment<6>(6 * i), qd.segment<6>(6 * i),
                                                  qdd.segment<6>(6 * i), fe);
  return id;
}

Eigen::Matrix<double, 6, kChains * kChainJoints> actuationMatrix() {
  Eigen::Matrix<double, 6, kChains * kChainJoints> S = Eigen::Matrix<double, 6, kChains * kChainJoints>::Zero();
  for (int i = 0; i < kChains; ++i) {
    S(2 * i, 6 * i + 1) = 1.0;
    S(2 * i + 1, 6 * i + 2) = 1.0;
  }
  return S;
}

MultiplierSolution solveMultiplierForm(const Model& model, const OpenChainDynamics& chains, const JointVector& q,
                                       const JointVector& qd, const JointVector& qdd, const Vector6d& fe) {
  if (!q.allFinite() || !qd.allFinite() || !qdd.allFinite() || !fe.allFinite())
    throw core::InvalidInputError("rrrur3 multiplier-form dynamics: non-finite input");
  const auto frames = allFrames(model, q);
  Eigen::Matrix<double, 18, 18> A;
  A.leftCols<6>() = actuationMatrix().transpose();
  A.rightCols<12>() = closureJacobian(frames).transpose();
  const Eigen::PartialPivLU<Eigen::Matrix<double, 18, 18>> lu(A);
  const double rcond = lu.rcond();
  if (!(rcond >= kParallelRcondMultiplier)) throw ParallelSingular("multiplier form [S^T | G^T]", rcond);
  const Eigen::Matrix<double, 18, 1> x = lu.solve(openChainInverseDynamics(chains, frames, q, qd, qdd, fe));
  return {x.head<6>(), x.tail<12>()};
}

}  // namespace mechsim::rrrur3
