#pragma once
// A rigid body's mass properties and its Newton–Euler inertial wrench.
#include <Eigen/Core>
#include <string>

namespace mechsim::core {

struct RigidBodyInertia {
  double mass = 0.0;
  Eigen::Vector3d centerOfMass = Eigen::Vector3d::Zero();    // in the body frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();         // about the CoM, body-frame axes
};

// Force and moment, world components; the moment point is stated where a wrench is used.
struct Wrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
};

// Inertial-minus-gravity wrench about the CoM (world): F* = m (a_G − g), M* = I_w α + ω × I_w ω with
// I_w = R I Rᵀ. R: body → world; a_G: CoM acceleration; ω, α: angular velocity and acceleration.
Wrench inertialWrench(const RigidBodyInertia& body, const Eigen::Matrix3d& R, const Eigen::Vector3d& comAcceleration,
                      const Eigen::Vector3d& omega, const Eigen::Vector3d& alpha, const Eigen::Vector3d& gravity);

// Throws InvalidInputError unless the inertia is symmetric, positive definite and satisfies the
// triangle inequalities of its principal moments (each ≤ the sum of the other two), i.e. it is
// the inertia of some real body. `name` goes into the message (e.g. "platform inertia I_pp").
void requirePhysicalInertia(const Eigen::Matrix3d& inertia, const std::string& name);

// Kinetic energy ½ m |v_G|² + ½ ωᵀ I_w ω (world quantities, R: body → world).
double kineticEnergy(const RigidBodyInertia& body, const Eigen::Matrix3d& R, const Eigen::Vector3d& comVelocity,
                     const Eigen::Vector3d& omega);

}  // namespace mechsim::core
