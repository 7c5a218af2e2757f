#pragma once
// Loop closure of the three chains at the platform (rrrur3.md §8.2) and the multiplier form of inverse
// dynamics (rrrur3.md §7.2): [Sᵀ | Gᵀ] [τ; λ] = M q̈ + c − Q.
#include <Eigen/Core>

#include "mechsim/rrrur3/chain_dynamics.hpp"
#include "mechsim/rrrur3/inverse_kinematics.hpp"

namespace mechsim::rrrur3 {

inline constexpr int kConstraints = 12;
inline constexpr double kParallelRcondMultiplier = 1e-12;
using ClosureVector = Eigen::Matrix<double, kConstraints, 1>;
using ClosureJacobian = Eigen::Matrix<double, kConstraints, kChains * kChainJoints>;

// Φ_k = [p_k − p_1; ½ vee(R_k R_1ᵀ − R_1 R_kᵀ)], k = 2, 3.
ClosureVector closureResidual(const std::array<ChainFrames, kChains>& frames);
// G = [−J_1 J_2 0; −J_1 0 J_3] (= ∂Φ/∂q on Φ = 0).
ClosureJacobian closureJacobian(const std::array<ChainFrames, kChains>& frames);
// γ = [b_2 − b_1; b_3 − b_1], b_k = J̇_k q̇_k.
ClosureVector closureBias(const std::array<ChainFrames, kChains>& frames, const JointVector& qd);

std::array<ChainFrames, kChains> allFrames(const Model& model, const JointVector& q);

// ID of all chains stacked: M q̈ + c − Q (18).
JointVector openChainInverseDynamics(const OpenChainDynamics& chains, const std::array<ChainFrames, kChains>& frames,
                                     const JointVector& q, const JointVector& qd, const JointVector& qdd,
                                     const Vector6d& fe);

struct MultiplierSolution {
  Vector6d tau;          // (τ76, τ98) per chain
  ClosureVector lambda;  // λ_2, λ_3: wrench [force; moment about P] (world) on the tips of chains 2, 3
};
// Throws ParallelSingular if [Sᵀ | Gᵀ] is singular.
MultiplierSolution solveMultiplierForm(const Model& model, const OpenChainDynamics& chains, const JointVector& q,
                                       const JointVector& qd, const JointVector& qdd, const Vector6d& fe);

// Actuation matrix S (6 × 18): τ enters rows 6i + 1 and 6i + 2 of the joint equations.
Eigen::Matrix<double, 6, kChains * kChainJoints> actuationMatrix();

}  // namespace mechsim::rrrur3
