#pragma once
// Results of the rus6 inverse dynamics: actuator torques t^i and the joint reactions of every leg,
// in world components with the thesis's sign conventions (rus6.md §6), and their thesis-local components.
#include <array>

#include "mechsim/rus6/leg_kinematics.hpp"

namespace mechsim::rus6 {

// Axis of the U-joint reaction moment (rus6.md §6.1, erratum U1).
enum class UMomentAxis {
  correct,  // y_7, perpendicular to both U axes (default; an ideal Hooke joint)
  thesis,   // y_8, the rod axis, as (3.17), (3.23) write it (78×78 formulation only)
};
// The unit axis in world components.
Eigen::Vector3d uMomentAxis(const LegKinematics& k, UMomentAxis axis);

struct LegReactions {
  Eigen::Vector3d F5, M5;  // base → crank (M5 ⟂ x4)
  Eigen::Vector3d F8, M8;  // crank → rod (M8 along the U moment axis)
  Eigen::Vector3d F9;      // rod → platform (the S joint transmits no moment)
};

struct DynamicsResult {
  Vector6d tau = Vector6d::Zero();  // t^i about +x4 (N·m)
  std::array<LegReactions, kLegs> legs;
};

// Thesis-local components: f5 (frame 5), m5 (along y5, z5), f8 (frame 8), m8 (scalar along the U
// moment axis), f9 (frame 8).
struct LocalReactions {
  Eigen::Vector3d f5, f8, f9;
  Eigen::Vector2d m5;
  double m8;
};
LocalReactions toThesisLocal(const LegKinematics& k, const LegReactions& r, UMomentAxis axis);

}  // namespace mechsim::rus6
