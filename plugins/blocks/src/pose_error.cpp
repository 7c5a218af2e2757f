#include "mechsim/blocks/pose_error.hpp"

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "mechsim/core/rotations.hpp"

namespace mechsim::blocks {

namespace {
const char* const kChannels[6] = {"x", "y", "z", "alpha", "beta", "gamma"};
const char* const kAxes[3] = {"x", "y", "z"};
}  // namespace

PoseError::PoseError() : ComponentBase(kKind, kDescription) {
  // refs[0]: desired, refs[1]: measured, in channel order.
  std::vector<ValueRef> refs[2];
  const char* names[2] = {"desired", "measured"};
  Pose* storage[2] = {&desired_, &measured_};
  for (int p = 0; p < 2; ++p) {
    for (int c = 0; c < 6; ++c)
      refs[p].push_back(addInput(std::string(names[p]) + "." + kChannels[c], &(*storage[p])[c], c < 3 ? "m" : "rad",
                                 std::string(names[p]) + (c < 3 ? " position, world" : " Z-Y-Z angle")));
    addPort(names[p], Causality::input, refs[p]);
  }
  // Each position error component depends on its own coordinate; the norm on all three; the
  // orientation error on all six angles.
  std::vector<ValueRef> positionInputs, angleInputs;
  for (int p = 0; p < 2; ++p) {
    positionInputs.insert(positionInputs.end(), refs[p].begin(), refs[p].begin() + 3);
    angleInputs.insert(angleInputs.end(), refs[p].begin() + 3, refs[p].end());
  }
  std::vector<ValueRef> position, orientation;
  for (int c = 0; c < 3; ++c)
    position.push_back(addOutput(std::string("position_error.") + kAxes[c], &positionError_[c], "m",
                                 "desired minus measured position, world", sdk::dependsOn({refs[0][c], refs[1][c]})));
  for (int c = 0; c < 3; ++c)
    orientation.push_back(addOutput(std::string("orientation_error.") + kAxes[c], &orientationError_[c], "rad",
                                    "rotation vector of R_d R_m^T, world", sdk::dependsOn(angleInputs)));
  addPort("position_error", Causality::output, position);
  addPort("orientation_error", Causality::output, orientation);
  addOutput("position_error.norm", &positionNorm_, "m", "norm of the position error", sdk::dependsOn(positionInputs));
  addOutput("orientation_error.angle", &angle_, "rad", "rotation angle of R_d R_m^T, in [0, pi]",
            sdk::dependsOn(angleInputs));
}

void PoseError::evaluateOutputs() {
  positionError_ = desired_.head<3>() - measured_.head<3>();
  positionNorm_ = positionError_.norm();
  const Eigen::Matrix3d error =
      core::zyzToMatrix(desired_.tail<3>()) * core::zyzToMatrix(measured_.tail<3>()).transpose();
  // Through the quaternion: Eigen's angle is 2 atan2(|v|, |w|), accurate for small and large angles.
  const Eigen::AngleAxisd rotation{Eigen::Quaterniond(error)};
  angle_ = rotation.angle();
  orientationError_ = rotation.angle() * rotation.axis();
}

}  // namespace mechsim::blocks
