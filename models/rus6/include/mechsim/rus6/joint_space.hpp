#pragma once
// The 36 joint coordinates of rus6 (per leg θ5, θ7, θ8, θ10, θ11, θ12, legs 1..6) as one vector,
// the platform motion they imply (forward kinematics through a leg's serial chain
// R → U → S → platform), and the task coordinates (x, y, z, ψ, θ, φ) with Z-Y-Z rates of a
// platform motion. Used by the plugin layer, which speaks in joint and task vectors.
#include <Eigen/Core>

#include "mechsim/rus6/inverse_kinematics.hpp"

namespace mechsim::rus6 {

inline constexpr int kJointCoordinates = 6 * kLegs;

// level 0: positions, 1: rates, 2: accelerations.
Eigen::VectorXd jointVector(const IkSolution& ik, int level);

// Forward kinematics from the joint vectors: pose always; twist if v is non-empty, its rate if a is
// non-empty too. Uses the first leg whose S-joint angles are not degenerate (sin θ11 ≥ ε_S) for
// the rates. Throws InvalidInputError for wrong sizes or non-finite values.
PlatformMotion platformFromJoints(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                  const Eigen::VectorXd& a);
// σ_i of the legs in a joint configuration.
Branch branchOfJoints(const Model& model, const Eigen::VectorXd& q);

// Task coordinates of a platform motion: position, Z-Y-Z angles and their rates up to `level`.
// At gimbal lock (sin θ < lockTolerance) the convention φ := 0, ψ := atan2(R10, R00) holds, with
// ψ̇ = ω_z, θ̇ = ω·n_y, φ̇ = 0 (and likewise for the accelerations).
struct TaskVectors {
  Vector6d pose = Vector6d::Zero(), rates = Vector6d::Zero(), accelerations = Vector6d::Zero();
  bool gimbalLock = false;
};
TaskVectors taskFromPlatform(const PlatformMotion& m, IkLevel level, double lockTolerance = 1e-9);

}  // namespace mechsim::rus6
