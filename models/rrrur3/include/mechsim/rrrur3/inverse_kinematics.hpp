#pragma once
// Closed-form inverse kinematics per chain (rrrur3.md §5.1), branch codes (rrrur3.md §5.2), velocity and
// acceleration IK by linear solves (rrrur3.md §5.3, §5.4) and the singularity checks of rrrur3.md §5.5.
//
// Joint vectors are chain-major: q = (q_1, q_2, q_3), q_i = (θ54, θ76, θ98, θ1110, θ1211, θ1413)_i.
// Chains are 0-based in code; errors report them 1..3.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "mechsim/rrrur3/model.hpp"
#include "mechsim/rrrur3/platform.hpp"

namespace mechsim::rrrur3 {

using JointVector = Eigen::Matrix<double, kChains * kChainJoints, 1>;
using BranchCodes = std::array<int, kChains>;

inline constexpr double kOrientationTolerance = 1e-9;  // |sin A| for position IK
inline constexpr double kReachTolerance = 1e-12;       // |s_U|, |c98| beyond 1 before refusing
inline constexpr double kSerialTolerance = 1e-6;       // factors of det J_i for rate IK

struct ChainSolution {
  int code = 0;         // 4 b_A + 2 b_U + b_E
  Vector6d q;           // wrapped into (−π, π]
  bool serialSingular;  // a factor of det J_i is below kSerialTolerance
};

// Every real solution of chain `chain` (0..2), ordered by code; empty if no code reaches.
// Throws OrientationSingular or UnreachableUPlane, which no code can avoid.
std::vector<ChainSolution> solveChainAll(const Model& model, int chain, const PlatformPose& pose);
// The solution with the given code; throws UnreachableReach (or the errors above).
Vector6d solveChain(const Model& model, int chain, const PlatformPose& pose, int code);

// The code read off a solution by the inequalities of rrrur3.md §5.2.
int branchCode(const Vector6d& q);
// sin θ98, cos θ1211, sin A: the factors of det J_i / (h87 h109 h1312).
Eigen::Vector3d serialFactors(const Vector6d& q);
// Throws SerialSingular naming the chain and factor if any factor is below kSerialTolerance.
void requireSerialRegular(int chain, const Vector6d& q, int code);

// One solution per chain (default codes 0, 0, 0).
JointVector inverseKinematics(const Model& model, const PlatformPose& pose, const BranchCodes& codes = {0, 0, 0});
// J_i q̇_i = V_P per chain.
JointVector velocityIk(const Model& model, const JointVector& q, const Vector6d& twist);
// J_i q̈_i = A_P − J̇_i q̇_i per chain.
JointVector accelerationIk(const Model& model, const JointVector& q, const JointVector& qd,
                           const Vector6d& platformAcceleration);

// Tracking mode (rrrur3.md §5.2): per chain, the solution nearest the previous one in wrapped max-norm;
// throws BranchSwitch if its code differs from the previous code.
class BranchTracker {
 public:
  explicit BranchTracker(const BranchCodes& initialCodes = {0, 0, 0}) : codes_(initialCodes) {}
  JointVector track(const Model& model, const PlatformPose& pose);
  // One chain only (the first call per chain solves with its initial code).
  Vector6d trackChain(const Model& model, int chain, const PlatformPose& pose);
  const BranchCodes& codes() const noexcept { return codes_; }

 private:
  BranchCodes codes_;
  JointVector previous_ = JointVector::Zero();
  std::array<bool, kChains> started_{};
};

// Wraps an angle into (−π, π].
double wrapAngle(double angle);

}  // namespace mechsim::rrrur3
