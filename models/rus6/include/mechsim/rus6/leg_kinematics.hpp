#pragma once
// Forward kinematics of one R-U-S leg from its joint coordinates θ = (θ5, θ7, θ8) and their rates
// (rus6.md §3.2, §5.4, §5.5, §5.7): frames, joint centres, the leg Jacobian J (Ṡ = J θ̇), body angular
// velocities and accelerations. IK fills the same structure after solving for θ; the
// forward-dynamics residual fills it from the DAE state.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mechsim/rus6/model.hpp"

namespace mechsim::rus6 {

struct LegKinematics {
  Eigen::Vector3d theta = Eigen::Vector3d::Zero();      // θ5, θ7, θ8
  Eigen::Vector3d thetaDot = Eigen::Vector3d::Zero();
  Eigen::Vector3d thetaDdot = Eigen::Vector3d::Zero();
  // Position level (world).
  Eigen::Matrix3d Q5, Q8;       // crank and rod frames
  Eigen::Vector3d A, B, S;      // R, U and S centres (S as reached by the leg)
  Eigen::Vector3d a, b;         // B − A = d6 y5, S − B = d9 y8
  Eigen::Vector3d x4, z8, x8;   // R axis, rod-frame axes
  Eigen::Matrix3d J;            // [x4 × (S − A), x4 × b, z8 × b]
  double D = 0;                 // b · (x4 × a): zero at the crank dead-centre
  // Velocity level.
  Eigen::Vector3d omega2, omega3, Bdot, Sdot;
  Eigen::Vector3d c;            // S̈ − J θ̈ (velocity-product term)
  // Acceleration level.
  Eigen::Vector3d alpha2, alpha3, Bddot, Sddot;
};

// Position level for leg i (0-based). Leaves the velocity and acceleration levels untouched.
void setLegPosition(const Model& model, int i, const Eigen::Vector3d& theta, LegKinematics& k);
// Velocity level (needs the position level).
void setLegVelocity(const Eigen::Vector3d& thetaDot, LegKinematics& k);
// Acceleration level (needs the velocity level).
void setLegAcceleration(const Eigen::Vector3d& thetaDdot, LegKinematics& k);

// Centres of mass of crank (G2) and rod (G3), world, with velocities and accelerations.
struct LegCentresOfMass {
  Eigen::Vector3d G2, G3, vG2, vG3, aG2, aG3;
};
LegCentresOfMass legCentresOfMass(const Model& model, const LegKinematics& k);

}  // namespace mechsim::rus6
