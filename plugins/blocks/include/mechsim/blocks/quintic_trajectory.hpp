#pragma once
// trajectory.quintic: a 6-channel pose trajectory (x, y, z and Z-Y-Z angles α, β, γ) moving from a
// start pose to an end pose on the 10-15-6 quintic (core::QuinticPoseTrajectory), with the
// world-frame angular velocity and acceleration of the angle path. Outputs depend on time only.
#include <Eigen/Core>
#include <optional>

#include "mechsim/core/pose_trajectory.hpp"
#include "mechsim/sdk/component_base.hpp"

namespace mechsim::blocks {

class QuinticTrajectory final : public sdk::ComponentBase {
 public:
  static constexpr const char* kKind = "trajectory.quintic";
  static constexpr const char* kDescription =
      "6-channel quintic (10-15-6) pose trajectory: x, y, z and Z-Y-Z angles, with world angular velocity";
  QuinticTrajectory();

 private:
  using Pose = core::QuinticPoseTrajectory::Pose;
  void onEnterInitialization(double tolerance, double startTime, double stopTime) override;
  // Outputs at the component's current time (after exitInitialization and after every doStep).
  void evaluateOutputs() override;
  void step(double, double) override {}  // stateless: the outputs are a function of time

  Pose start_ = Pose::Zero(), end_ = Pose::Zero();
  double startTime_ = 0.0, duration_ = 1.0;
  Pose position_ = Pose::Zero(), velocity_ = Pose::Zero(), acceleration_ = Pose::Zero();
  Eigen::Vector3d angularVelocity_ = Eigen::Vector3d::Zero(), angularAcceleration_ = Eigen::Vector3d::Zero();
  std::optional<core::QuinticPoseTrajectory> trajectory_;  // built from the parameters on initialization
};

}  // namespace mechsim::blocks
