#include "mechsim/rrrur3/reduced_statics.hpp"

#include "mechsim/rrrur3/errors.hpp"

namespace mechsim::rrrur3 {

namespace {
constexpr int kPassive[4] = {0, 3, 4, 5};  // θ54, θ1110, θ1211, θ1413
constexpr int kActuated[2] = {1, 2};       // θ76, θ98
}  // namespace

Vector6d ReducedSolution::F45(const ChainFrames& f, int chain) const {
  return (Vector6d() << f.R14.transpose() * w[chain].force, f.R14.transpose() * w[chain].moment).finished();
}

void reducedMatrix(const std::array<ChainFrames, kChains>& frames, ReducedMatrix& A) {
  A.setZero();
  for (int i = 0; i < kChains; ++i) {
    const Matrix6d J = chainJacobian(frames[i]);
    for (int k = 0; k < 4; ++k) A.block<1, 6>(4 * i + k, 6 * i) = J.col(kPassive[k]).transpose();
    A.block<6, 6>(12, 6 * i).setIdentity();  // Σ f_i and Σ moments about P
  }
}

ReducedSolution solveReduced(const MechanismLoads& loads) {
  ReducedMatrix A;
  reducedMatrix(loads.frames, A);
  Eigen::Matrix<double, 18, 1> rhs;
  std::array<Vector6d, kChains> tauLinks;
  for (int i = 0; i < kChains; ++i) {
    tauLinks[i] = jointTorques(loads.frames[i], loads.links[i], core::Wrench{});
    for (int k = 0; k < 4; ++k) rhs[4 * i + k] = -tauLinks[i][kPassive[k]];
  }
  const Eigen::Vector3d& P = loads.frames[0].P;
  const core::Wrench& d5 = loads.platform.dAlembert;
  rhs.segment<3>(12) = d5.force - loads.externalAtP.force;
  rhs.segment<3>(15) = d5.moment + (loads.platform.cog - P).cross(d5.force) - loads.externalAtP.moment;
  const Eigen::PartialPivLU<ReducedMatrix> lu(A);
  ReducedSolution s;
  s.rcond = lu.rcond();
  if (!(s.rcond >= kParallelRcond)) throw ParallelSingular("reduced 18x18 statics", s.rcond);
  const Eigen::Matrix<double, 18, 1> x = lu.solve(rhs);
  for (int i = 0; i < kChains; ++i) {
    const ChainFrames& f = loads.frames[i];
    const Vector6d wP = x.segment<6>(6 * i);
    const Matrix6d J = chainJacobian(f);
    for (int k = 0; k < 2; ++k) s.tau[2 * i + k] = tauLinks[i][kActuated[k]] + J.col(kActuated[k]).dot(wP);
    s.w[i].force = wP.head<3>();
    s.w[i].moment = wP.tail<3>() + (f.P - f.O13).cross(wP.head<3>());  // about o1413
  }
  return s;
}

}  // namespace mechsim::rrrur3
