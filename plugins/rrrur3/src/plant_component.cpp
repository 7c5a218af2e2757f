#include "mechsim/rrrur3_plugin/plant_component.hpp"

#include <Eigen/Geometry>

#include "mechsim/core/error.hpp"
#include "mechsim/core/rotations.hpp"
#include "mechsim/rrrur3/thesis_trajectory.hpp"

namespace mechsim::rrrur3_plugin {

PlantComponent::PlantComponent() : Rrrur3Component(kKind, kDescription) {
  Eigen::Map<Vector6d>(initial_.data()) = rrrur3::thesisStartPose();  // start value: the thesis start, at rest
  declareModelParameters();
  declareBranchCodes();
  const char* task[6] = {"x", "y", "z", "alpha", "beta", "gamma"};
  for (int c = 0; c < 12; ++c)
    addParameter(std::string(c < 6 ? "initial." : "initial_rate.") + task[c % 6], &initial_[c],
                 c < 3 ? "m" : c < 6 ? "rad" : c < 9 ? "m/s" : "rad/s",
                 "initial platform task coordinate (Z-Y-Z) or its rate; assembled by IK on the branch codes");
  addParameter("restart_on_input_change", &restartOnInputChange_,
               "false: IDA integrates through the held-torque steps (default); true: re-initialise it consistently "
               "whenever the torques change (rrrur3.md §8.4; trocar: 1.6x the CPU time, platform within 4e-7 m)");
  declareExternalLoad();
  std::vector<ValueRef> tau;
  for (int k = 0; k < 6; ++k)
    tau.push_back(addInput(torqueName(k), &torque_[k], "N.m", "actuator torque on the distal body (+axis), held over a step"));
  addPort("torque", Causality::input, tau);
  const char* names[13] = {"platform.x",  "platform.y",  "platform.z",  "platform.qw", "platform.qx",
                           "platform.qy", "platform.qz", "platform.vx", "platform.vy", "platform.vz",
                           "platform.wx", "platform.wy", "platform.wz"};
  const char* units[13] = {"m", "m", "m", "1", "1", "1", "1", "m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"};
  std::vector<ValueRef> refs;
  for (int k = 0; k < 13; ++k)
    refs.push_back(addOutput(names[k], &platform_[k], units[k], "measured platform state (world)", sdk::stateOnly));
  addPort("position", Causality::output, {refs.begin(), refs.begin() + 3});
  addPort("orientation", Causality::output, {refs.begin() + 3, refs.begin() + 7});
  addPort("velocity", Causality::output, {refs.begin() + 7, refs.begin() + 10});
  addPort("angular_velocity", Causality::output, {refs.begin() + 10, refs.end()});
  std::vector<ValueRef> q, v;
  for (int k = 0; k < 18; ++k) {
    q.push_back(addOutput(jointName(k / 6, k % 6, "theta"), &joints_[k], "rad", "joint position", sdk::stateOnly));
    v.push_back(
        addOutput(jointName(k / 6, k % 6, "omega"), &joints_[18 + k], "rad/s", "joint velocity", sdk::stateOnly));
  }
  addPort("joint_position", Causality::output, q);
  addPort("joint_velocity", Causality::output, v);
  addOutput("constraint_residual", &residual_, "1", "max(|Phi|, |G v|) of the loop closure (m, rad, m/s, rad/s)",
            sdk::stateOnly);
  addOutput("energy", &energy_, "J", "kinetic + potential energy", sdk::stateOnly);
  // Declared last so that earlier value references stay those of version 1.0.
  addParameter("jacobian_reuse", &jacobianReuse_, "1", sdk::kJacobianReuseDescription);
  declareSolverStatistics(solver_);
  // The task-space ports of every parallel-robot plant (rus6.plant has the same), so that a
  // controller written for one connects to the other: pose (x, y, z and the Z-Y-Z angles),
  // quaternion (scalar first), linear and angular velocity, all in the world frame. Declared after
  // the version-1.0 variables, whose value references stay.
  std::vector<ValueRef> zyz;
  const char* angles[3] = {"platform.psi", "platform.theta", "platform.phi"};
  for (int k = 0; k < 3; ++k)
    zyz.push_back(addOutput(angles[k], &zyz_[k], "rad",
                            "platform orientation as Z-Y-Z angles, world (phi := 0 where sin(theta) < 1e-9)", sdk::stateOnly));
  addPort("pose", Causality::output, {refs[0], refs[1], refs[2], zyz[0], zyz[1], zyz[2]});
  addPort("quaternion", Causality::output, {refs.begin() + 3, refs.begin() + 7});
  addPort("linear_velocity", Causality::output, {refs.begin() + 7, refs.begin() + 10});
}

void PlantComponent::onEnterInitialization(double tolerance, double, double) {
  buildModel();
  sdk::requireJacobianReuse("jacobian_reuse", jacobianReuse_);
  tolerance_ = tolerance;
  rrrur3::PlantOptions options;
  if (tolerance > 0.0) options.relativeTolerance = tolerance;
  options.restartOnInputChange = restartOnInputChange_;
  options.jacobianReuseCjChange = jacobianReuse_;
  plant_ = std::make_unique<rrrur3::Plant>(model(), options);
}

void PlantComponent::onExitInitialization() {
  const Eigen::Map<const Vector6d> pose(initial_.data()), rates(initial_.data() + 6);
  const rrrur3::PlatformMotion m = rrrur3::motionFromTask(pose, rates, Vector6d::Zero());
  const JointVector q = rrrur3::inverseKinematics(model(), m.pose, codes());
  plant_->initialize(time(), q, rrrur3::velocityIk(model(), q, m.twist()), externalLoad());
  publish();
}

void PlantComponent::step(double, double h) {
  plant_->system().setExternalLoad(externalLoad());
  plant_->step(h, Eigen::Map<const Vector6d>(torque_.data()));
  publish();
}

void PlantComponent::publish() {
  const rrrur3::PlatformPose pose = plant_->platformPose();
  const Eigen::Quaterniond quat(pose.R);
  const rrrur3::ChainFrames f = rrrur3::chainFrames(model().chain[0], plant_->q().head<6>());
  const Vector6d twist = rrrur3::chainJacobian(f) * plant_->v().head<6>();
  Eigen::Map<Eigen::Vector3d>(platform_.data()) = pose.P;
  platform_[3] = quat.w();
  platform_[4] = quat.x();
  platform_[5] = quat.y();
  platform_[6] = quat.z();
  Eigen::Map<Eigen::Vector3d>(zyz_.data()) = core::matrixToZyz(pose.R);
  Eigen::Map<Vector6d>(platform_.data() + 7) = twist;
  Eigen::Map<JointVector>(joints_.data()) = plant_->q();
  Eigen::Map<JointVector>(joints_.data() + 18) = plant_->v();
  residual_ = plant_->constraintResidual();
  energy_ = plant_->energy();
  solver_.set(plant_->statistics());
}

std::vector<double> PlantComponent::saveInternalState() const {
  plant_->requestRestart();  // a run resumed from this state restarts here, and so does this one
  std::vector<double> s(1 + 36);
  s[0] = plant_->time();
  Eigen::Map<JointVector>(s.data() + 1) = plant_->q();
  Eigen::Map<JointVector>(s.data() + 19) = plant_->v();
  return s;
}

void PlantComponent::restoreInternalState(const std::vector<double>& s) {
  if (s.size() != 37) throw core::InvalidInputError("rrrur3.plant restoreState: expected 37 internal values");
  plant_->restore(s[0], Eigen::Map<const JointVector>(s.data() + 1), Eigen::Map<const JointVector>(s.data() + 19));
  publish();
}

}  // namespace mechsim::rrrur3_plugin
