#pragma once
// tracking.pose_error: the tracking error between a desired and a measured pose (x, y, z and Z-Y-Z
// angles α, β, γ, the layout of trajectory.quintic's `position`). Position error e = p_d − p_m and
// its norm; orientation error as the rotation vector of R_d R_mᵀ (world frame) and its angle. The
// angles are compared through their rotation matrices, so the error stays right at the Z-Y-Z
// singularity β ≈ 0, where α and γ are not separable and their differences mean nothing.
#include <Eigen/Core>

#include "mechsim/sdk/component_base.hpp"

namespace mechsim::blocks {

class PoseError final : public sdk::ComponentBase {
 public:
  static constexpr const char* kKind = "tracking.pose_error";
  static constexpr const char* kDescription =
      "tracking error of a pose (x, y, z, Z-Y-Z): position error and norm, rotation vector of R_d R_m^T and angle";
  PoseError();

 private:
  void evaluateOutputs() override;
  void step(double, double) override {}  // stateless: pure feedthrough

  using Pose = Eigen::Matrix<double, 6, 1>;
  Pose desired_ = Pose::Zero(), measured_ = Pose::Zero();
  Eigen::Vector3d positionError_ = Eigen::Vector3d::Zero(), orientationError_ = Eigen::Vector3d::Zero();
  double positionNorm_ = 0.0, angle_ = 0.0;
};

}  // namespace mechsim::blocks
