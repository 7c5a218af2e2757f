#pragma once
// Closed-form leg inverse kinematics (humanoid.md §8): hip universal joint centre, planar hip–knee–ankle,
// spherical Y–X–Z ankle, for position, velocity and acceleration; knee branch θ_76 ≥ 0,
// cos θ_54 ≥ 0, cos θ_109 ≥ 0. Rates and accelerations solve the 6×6 leg Jacobian at the ankle
// centre (toe column dropped: the toe is locked). Errors name the leg and the reason.
#include <string>

#include "mechsim/humanoid/humanoid_model.hpp"

namespace mechsim::humanoid {

// Pose, twist and acceleration of a rigid frame: world orientation Q, a point's position, world
// angular velocity/acceleration and the point's velocity/acceleration.
struct FrameMotion {
  Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega = Eigen::Vector3d::Zero(), velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d alpha = Eigen::Vector3d::Zero(), acceleration = Eigen::Vector3d::Zero();
};

enum class IkLevel { position, velocity, acceleration };

// Input of the whole-body IK: pelvis (point c), both feet (the toes frame Q_p = Q_15 and the point
// chosen by ik.foot_point), and the 8 upper-body joints (ν 20–27), passed through.
struct IkTarget {
  FrameMotion pelvis;
  FrameMotion foot[2];
  Eigen::Matrix<double, 8, 1> upperQ = Eigen::Matrix<double, 8, 1>::Zero(), upperV = upperQ, upperA = upperQ;
};

class LegIk {
 public:
  explicit LegIk(const HumanoidModel& model);

  // Fills q (29), v (28), a (28) up to `level`. Throws UnreachableError or SingularityError naming
  // the leg; a singular leg in a position-only request returns the angles and sets *warning.
  void solve(const IkTarget& target, IkLevel level, Eigen::VectorXd& q, Eigen::VectorXd& v, Eigen::VectorXd& a,
             std::string* warning = nullptr);

 private:
  // Position of one leg: writes θ into q and returns the singularity message ("" if regular).
  std::string legAngles(const IkTarget& target, Side s, Eigen::VectorXd& q) const;
  Eigen::Vector3d ankleCentre(const FrameMotion& foot, Side s) const;

  const HumanoidModel& model_;
  core::TreeData data_;
  Eigen::MatrixXd J_;
};

}  // namespace mechsim::humanoid
