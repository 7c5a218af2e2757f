#pragma once
// Forward kinematics of one chain (rrrur3.md §3.3): every frame, the joint axes z_j and points o_j, the
// Jacobian at the platform centre P (rrrur3.md §5.3) and the rate recursion of rrrur3.md §7.1.
//
// Joint j (0-based) = θ54, θ76, θ98, θ1110, θ1211, θ1413. The body moved by joint j is body 1, 2,
// 3, the U cross, body 4 and the platform (frame 5, 7, 9, 11, 12, 17).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "mechsim/rrrur3/model.hpp"

namespace mechsim::rrrur3 {

// Index of the joint whose distal body is link b (0-based links 1..4) and of the platform.
inline constexpr std::array<int, kLinks> kLinkJoint = {0, 1, 2, 4};
inline constexpr int kPlatformJoint = 5;

struct ChainFrames {
  Eigen::Matrix3d R5, R7, R9, R11, R12, R14, R17;  // world rotations of the frames
  Eigen::Vector3d O4, O6, O8, O10, O13, P;         // o54, o76, o98, oU, o1413, platform centre
  std::array<Eigen::Vector3d, kChainJoints> axis;   // z_j (world)
  std::array<Eigen::Vector3d, kChainJoints> point;  // o_j (world)
  // World rotation of link b (0..3: frames 5, 7, 9, 12).
  const Eigen::Matrix3d& linkRotation(int b) const;
};

ChainFrames chainFrames(const ChainGeometry& chain, const Vector6d& q);

// J_i: column j = [z_j × (P − o_j); z_j], so J q̇ = [ṗ_P; ω].
Matrix6d chainJacobian(const ChainFrames& frames);

// Rates of the bodies moved by each joint (world): ω_j, α_j of the body distal to joint j and the
// velocity/acceleration of the point o_j.
struct ChainMotion {
  std::array<Eigen::Vector3d, kChainJoints> omega, alpha, pointVelocity, pointAcceleration;
  // Velocity / acceleration of a point x fixed to the body distal to joint j.
  Eigen::Vector3d velocity(const ChainFrames& f, int j, const Eigen::Vector3d& x) const;
  Eigen::Vector3d acceleration(const ChainFrames& f, int j, const Eigen::Vector3d& x) const;
};

ChainMotion chainMotion(const ChainFrames& frames, const Vector6d& qd, const Vector6d& qdd);

// b_i = J̇_i q̇_i = [a_P; α] of the chain tip with q̈ = 0 (rrrur3.md §5.4).
Vector6d chainBiasAcceleration(const ChainFrames& frames, const Vector6d& qd);

}  // namespace mechsim::rrrur3
