#include "mechsim/rrrur3_plugin/inverse_dynamics_component.hpp"

#include <Eigen/Geometry>

#include "mechsim/core/error.hpp"
#include "mechsim/rrrur3/thesis_trajectory.hpp"

namespace mechsim::rrrur3_plugin {

InverseDynamicsComponent::InverseDynamicsComponent() : Rrrur3Component(kKind, kDescription) {
  declareModelParameters();
  declareBranchCodes();
  addParameter("kp", &kp_, "1/s2", "task-space position gain (>= 0; 0 = feedforward only)");
  addParameter("kd", &kd_, "1/s", "task-space velocity gain (>= 0)");
  declareTaskInputs();
  declareExternalLoad();
  // Start values: the measured state equals the thesis start pose at rest (as the task inputs).
  const rrrur3::PlatformPose start = rrrur3::poseFromTask(rrrur3::thesisStartPose());
  const Eigen::Quaterniond q(start.R);
  Eigen::Map<Eigen::Vector3d>(measured_.data()) = start.P;
  measured_[3] = q.w(), measured_[4] = q.x(), measured_[5] = q.y(), measured_[6] = q.z();
  const char* names[13] = {"measured.x",  "measured.y",  "measured.z",  "measured.qw", "measured.qx",
                           "measured.qy", "measured.qz", "measured.vx", "measured.vy", "measured.vz",
                           "measured.wx", "measured.wy", "measured.wz"};
  const char* units[13] = {"m", "m", "m", "1", "1", "1", "1", "m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"};
  std::vector<ValueRef> refs;
  for (int k = 0; k < 13; ++k)
    refs.push_back(addInput(names[k], &measured_[k], units[k], "measured platform state (for the task-space PD)"));
  addPort("measured_position", Causality::input, {refs.begin(), refs.begin() + 3});
  addPort("measured_orientation", Causality::input, {refs.begin() + 3, refs.begin() + 7});
  addPort("measured_velocity", Causality::input, {refs.begin() + 7, refs.begin() + 10});
  addPort("measured_angular_velocity", Causality::input, {refs.begin() + 10, refs.end()});
  const std::vector<ValueRef> inputs = allInputs();
  std::vector<ValueRef> tau, ff;
  for (int k = 0; k < 6; ++k) {
    tau.push_back(addOutput(torqueName(k), &torque_[k], "N.m", "actuator torque on the distal body (+axis)",
                            sdk::dependsOn(inputs)));
    ff.push_back(addOutput("feedforward." + torqueName(k), &feedforward_[k], "N.m",
                           "inverse dynamics at the desired motion", sdk::dependsOn(inputs)));
  }
  addPort("torque", Causality::output, tau);
  addPort("feedforward_torque", Causality::output, ff);
  addOutput("tracking_error.position", &positionError_, "m", "|p_d - p| of the measured platform",
            sdk::dependsOn(inputs));
  addOutput("tracking_error.orientation", &orientationError_, "rad", "angle of R_d R^T of the measured platform",
            sdk::dependsOn(inputs));
}

void InverseDynamicsComponent::onEnterInitialization(double, double, double) {
  if (!(kp_ >= 0.0) || !(kd_ >= 0.0)) throw core::InvalidInputError("parameters 'kp' and 'kd' must be >= 0");
  buildModel();
}

void InverseDynamicsComponent::evaluateOutputs() {
  const rrrur3::PlatformMotion d = desiredMotion();
  const Eigen::Quaterniond qm(measured_[3], measured_[4], measured_[5], measured_[6]);
  if (!(qm.norm() > 0.5)) throw core::InvalidInputError("measured_orientation is not a unit quaternion");
  const Eigen::Vector3d pm(measured_[0], measured_[1], measured_[2]);
  const Eigen::AngleAxisd rotationError(d.pose.R * qm.normalized().toRotationMatrix().transpose());
  Vector6d e, edot;
  e << d.pose.P - pm, rotationError.angle() * rotationError.axis();
  edot << d.velocity - Eigen::Vector3d(measured_[7], measured_[8], measured_[9]),
      d.omega - Eigen::Vector3d(measured_[10], measured_[11], measured_[12]);
  positionError_ = e.head<3>().norm();
  orientationError_ = rotationError.angle();

  const JointVector q = rrrur3::inverseKinematics(model(), d.pose, codes());
  const JointVector qd = rrrur3::velocityIk(model(), q, d.twist());
  const JointVector qddDesired = rrrur3::accelerationIk(model(), q, qd, d.accelerations());
  const rrrur3::MechanismLoads desiredLoads = rrrur3::computeLoads(model(), q, qd, qddDesired, externalLoad());
  const rrrur3::ReducedStatics reduced(desiredLoads.frames);  // one LU and one set of frames for both torques
  Eigen::Map<Vector6d>(feedforward_.data()) = reduced.solve(desiredLoads).tau;
  if (kp_ == 0.0 && kd_ == 0.0) {
    torque_ = feedforward_;
    return;
  }
  const JointVector qdd = rrrur3::accelerationIk(model(), q, qd, d.accelerations() + kd_ * edot + kp_ * e);
  Eigen::Map<Vector6d>(torque_.data()) =
      reduced.solve(rrrur3::computeLoads(model(), desiredLoads.frames, qd, qdd, externalLoad())).tau;
}

}  // namespace mechsim::rrrur3_plugin
