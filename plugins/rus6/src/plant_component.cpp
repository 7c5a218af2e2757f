#include "mechsim/rus6_plugin/plant_component.hpp"

#include <cmath>
#include <sstream>

#include "mechsim/core/error.hpp"
#include "mechsim/rus6/singularity_report.hpp"

namespace mechsim::rus6_plugin {

PlantComponent::PlantComponent() : Rus6Component(kKind, kDescription) {
  const char* task[6] = {"x", "y", "z", "psi", "theta", "phi"};
  for (int c = 0; c < 6; ++c)
    addParameter(std::string("start.") + task[c], &startPose_[c], c < 3 ? "m" : "rad", "initial platform pose (Z-Y-Z)");
  for (int c = 0; c < 3; ++c) {
    addParameter(std::string("start.v.") + "xyz"[c], &startTwist_[c], "m/s", "initial platform velocity, world");
    addParameter(std::string("start.omega.") + "xyz"[c], &startTwist_[3 + c], "rad/s",
                 "initial platform angular velocity, world");
  }
  addParameter("rtol", &rtol_, "1", "IDA relative tolerance; 0 = the tolerance of enterInitialization, else 1e-8");
  std::vector<ValueRef> tau;
  for (int i = 0; i < rus6::kLegs; ++i)
    tau.push_back(addInput("leg" + std::to_string(i + 1) + ".tau", &tau_[i], "N.m", "actuator torque t^i, held over the step"));
  addPort("tau", Causality::input, tau);

  std::vector<ValueRef> tasks[3];
  for (int level = 0; level < 3; ++level) {
    const Level& l = kLevels[level];
    const auto names = taskNames(l.suffix);
    for (int c = 0; c < 6; ++c)
      tasks[level].push_back(addOutput(names[c], &task_[level][c], c < 3 ? l.length : l.angle,
                                       "platform task coordinate (Z-Y-Z; phi := 0 at sin(theta) < 1e-9)", sdk::stateOnly));
    addPort(l.taskPort, Causality::output, tasks[level]);
  }
  std::vector<ValueRef> quaternion, omega;
  for (int c = 0; c < 4; ++c)
    quaternion.push_back(addOutput("platform.q" + std::to_string(c), &quaternion_[c], "1",
                                   "platform quaternion, scalar first", sdk::stateOnly));
  for (int c = 0; c < 3; ++c)
    omega.push_back(addOutput(std::string("platform.omega.") + "xyz"[c], &omega_[c], "rad/s",
                              "platform angular velocity, world", sdk::stateOnly));
  addPort("quaternion", Causality::output, quaternion);
  addPort("angular_velocity", Causality::output, omega);
  // With pose, quaternion and angular_velocity, the task-space ports of every parallel-robot
  // plant (rrrur3.plant has the same), so that a controller written for one connects to the other.
  addPort("position", Causality::output, {tasks[0][0], tasks[0][1], tasks[0][2]});
  addPort("linear_velocity", Causality::output, {tasks[1][0], tasks[1][1], tasks[1][2]});
  const char* jointPorts[2] = {"joints", "joint_rates"};
  for (int level = 0; level < 2; ++level) {
    std::vector<ValueRef> port;
    const auto names = jointNames(kLevels[level].suffix);
    for (int k = 0; k < rus6::kJointCoordinates; ++k)
      port.push_back(addOutput(names[k], &joints_[level][k], kLevels[level].angle, "joint coordinate (rus6.md §2)",
                               sdk::stateOnly));
    addPort(jointPorts[level], Causality::output, port);
  }
  addOutput("constraint_residual", &constraintResidual_, "m", "max of |Phi| (m) and |Phi_v v| (m/s)", sdk::stateOnly);
  addOutput("residual.position", &monitor_.positionResidual, "m", "max |Phi_i|", sdk::stateOnly);
  addOutput("residual.velocity", &monitor_.velocityResidual, "m/s", "max |Phi_v v|", sdk::stateOnly);
  addOutput("residual.norm", &monitor_.normResidual, "1", "| |q_p| - 1 |", sdk::stateOnly);
  addOutput("residual.mu", &monitor_.multiplierNorm, "m/s",
            "max |mu*| (GGL drift multipliers, GglDae::convergedDriftMultiplier)", sdk::stateOnly);
  addOutput("energy", &monitor_.energy, "J", "kinetic + potential energy", sdk::stateOnly);
  addOutput("work", &monitor_.work, "J", "input work of torques and tool loads since the start", sdk::stateOnly);
  for (int i = 0; i < rus6::kLegs; ++i) {
    const std::string leg = "leg" + std::to_string(i + 1);
    for (int c = 0; c < 3; ++c)
      addLocal(leg + ".F9_w." + "xyz"[c], &lambda_[3 * i + c], "N", "S-joint force rod -> platform, world (lambda)");
    addLocal(leg + ".branch", &sigma_[i], "current branch sign sigma (the plant never enforces a mode after t0)");
    addLocal(leg + ".cos_theta8", &cosTheta8_[i], "1", "|cos theta8| (U-joint margin)");
  }
  // Declared last so that earlier value references stay those of version 1.0.
  addParameter("jacobian_reuse", &jacobianReuse_, "1", sdk::kJacobianReuseDescription);
  declareSolverStatistics(solver_);
}

void PlantComponent::onEnterInitialization(double tolerance, double startTime, double stopTime) {
  Rus6Component::onEnterInitialization(tolerance, startTime, stopTime);
  rus6::requirePhysicalInertias(model().parameters());  // rus6.md §7.6: refuse before anything runs
  sdk::requireJacobianReuse("jacobian_reuse", jacobianReuse_);
}

void PlantComponent::onExitInitialization() {
  rus6::SimulationOptions options;
  options.relativeTolerance = rtol_ > 0 ? rtol_ : tolerance() > 0 ? tolerance() : 1e-8;
  options.jacobianReuseCjChange = jacobianReuse_;
  sim_ = std::make_unique<rus6::ForwardSimulation>(
      model(), rus6::toolLoadOf(model().parameters()),
      [this](double, core::ConstVectorRef, core::ConstVectorRef) { return tau_; }, options);
  rus6::PlatformMotion m = rus6::platformMotionFromZyz(startPose_, rus6::Vector6d::Zero(), rus6::Vector6d::Zero());
  m.v = startTwist_.head<3>();
  m.omega = startTwist_.tail<3>();
  rus6::IkSolution ik;
  rus6::inverseKinematics(model(), m, branch(), rus6::IkLevel::velocity, ik);
  sim_->start(time(), ik);
  // The torque inputs are set only after the initialization exchange has read this plant's
  // outputs, so the first step restarts with consistent v̇, λ for the torques it actually gets.
  restartPending_ = true;
  publish();
}

void PlantComponent::step(double t, double h) {
  if (restartPending_) sim_->restart(t, pendingY_.size() ? pendingY_ : sim_->y());
  else if (tau_ != heldTau_) sim_->continueAcrossTorqueJump(heldTau_, tau_);
  heldTau_ = tau_;
  restartPending_ = false;
  pendingY_.resize(0);
  const std::array<std::int64_t, rus6::kLegs> before = sigma_;
  try {
    sim_->advanceTo(t + h);
  } catch (const core::DaeError& e) {
    // IDA gives up where a leg nears a singular pose (the edge of the workspace): name the leg.
    std::ostringstream os;
    os.precision(10);
    os << e.what() << "; at t = " << t << " s " << rus6::singularityReport(sim_->state());
    throw core::DaeError(os.str(), e.time());
  }
  publish();
  reportBranchChanges(before, t + h);
}

void PlantComponent::reportBranchChanges(const std::array<std::int64_t, rus6::kLegs>& before, double t) {
  if (sigma_ == before) return;
  std::ostringstream os;
  for (int i = 0; i < rus6::kLegs; ++i)
    if (sigma_[i] != before[i])
      os << "leg " << i + 1 << ": branch sigma changed from " << std::showpos << before[i] << " to " << sigma_[i]
         << std::noshowpos << "; ";
  os << "by t = " << t << " s (a crank passed its dead centre in free motion, rus6.md §7.7)";
  warn(os.str());
}

std::vector<double> PlantComponent::saveInternalState() const {
  restartPending_ = true;  // the original run restarts here too, as a resumed one will
  return std::vector<double>(sim_->y().data(), sim_->y().data() + sim_->y().size());
}
void PlantComponent::restoreInternalState(const std::vector<double>& values) {
  if (values.size() != static_cast<std::size_t>(rus6::ForwardSimulation::kSize))
    throw core::InvalidInputError("rus6.plant: saved state has the wrong size");
  pendingY_ = Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  restartPending_ = true;
}

void PlantComponent::publish() {
  const rus6::IkSolution s = sim_->state();
  const rus6::TaskVectors task = rus6::taskFromPlatform(s.platform, rus6::IkLevel::acceleration);
  task_[0] = task.pose;
  task_[1] = task.rates;
  task_[2] = task.accelerations;
  quaternion_ = sim_->y().segment<4>(rus6::ForwardDynamicsSystem::kQuaternion).normalized();
  omega_ = s.platform.omega;
  for (int i = 0; i < rus6::kLegs; ++i) {
    const rus6::LegSolution& leg = s.legs[i];
    joints_[0].segment<3>(6 * i) = leg.k.theta;
    joints_[0].segment<3>(6 * i + 3) = leg.sJoint.angles;
    joints_[1].segment<3>(6 * i) = leg.k.thetaDot;
    joints_[1].segment<3>(6 * i + 3) = leg.sJoint.rates;
    sigma_[i] = leg.sigma;
    cosTheta8_[i] = std::abs(std::cos(leg.k.theta[2]));
  }
  monitor_ = sim_->monitor();
  constraintResidual_ = std::max(monitor_.positionResidual, monitor_.velocityResidual);
  lambda_ = sim_->y().segment<18>(rus6::ForwardDynamicsSystem::kPositions + rus6::ForwardDynamicsSystem::kVelocities);
  solver_.set(sim_->statistics());
}

}  // namespace mechsim::rus6_plugin
