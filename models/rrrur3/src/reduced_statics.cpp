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

namespace {
void fillReducedMatrix(const std::array<Matrix6d, kChains>& J, ReducedMatrix& A) {
  A.setZero();
  for (int i = 0; i < kChains; ++i) {
    for (int k = 0; k < 4; ++k) A.block<1, 6>(4 * i + k, 6 * i) = J[i].col(kPassive[k]).transpose();
    A.block<6, 6>(12, 6 * i).setIdentity();  // Σ f_i and Σ moments about P
  }
}
}  // namespace

void reducedMatrix(const std::array<ChainFrames, kChains>& frames, ReducedMatrix& A) {
  std::array<Matrix6d, kChains> J;
  for (int i = 0; i < kChains; ++i) J[i] = chainJacobian(frames[i]);
  fillReducedMatrix(J, A);
}

ReducedStatics::ReducedStatics(const std::array<ChainFrames, kChains>& frames) {
  for (int i = 0; i < kChains; ++i) J_[i] = chainJacobian(frames[i]);
  ReducedMatrix A;
  fillReducedMatrix(J_, A);
  lu_.compute(A);
  rcond_ = lu_.rcond();
  if (!(rcond_ >= kParallelRcond)) throw ParallelSingular("reduced 18x18 statics", rcond_);
}

ReducedSolution ReducedStatics::solve(const MechanismLoads& loads) const {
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
  const Eigen::Matrix<double, 18, 1> x = lu_.solve(rhs);
  ReducedSolution s;
  s.rcond = rcond_;
  for (int i = 0; i < kChains; ++i) {
    const ChainFrames& f = loads.frames[i];
    const Vector6d wP = x.segment<6>(6 * i);
    for (int k = 0; k < 2; ++k) s.tau[2 * i + k] = tauLinks[i][kActuated[k]] + J_[i].col(kActuated[k]).dot(wP);
    s.w[i].force = wP.head<3>();
    s.w[i].moment = wP.tail<3>() + (f.P - f.O13).cross(wP.head<3>());  // about o1413
  }
  return s;
}

ReducedSolution solveReduced(const MechanismLoads& loads) { return ReducedStatics(loads.frames).solve(loads); }

}  // namespace mechsim::rrrur3
