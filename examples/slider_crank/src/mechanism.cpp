#include "mechanism.hpp"

#include "mechsim/core/error.hpp"
#include "mechsim/sdk/guard.hpp"
#include "visuals.hpp"

namespace slider_crank {

using mechsim::Outcome;
using mechsim::sdk::guardOutcome;

namespace {

// Throws InvalidInputError unless x has n finite entries; `what` names the argument.
void require(const char* what, const Eigen::VectorXd& x, Eigen::Index n) {
  if (x.size() != n)
    throw mechsim::core::InvalidInputError(std::string(what) + " has " + std::to_string(x.size()) +
                                           " entries, expected " + std::to_string(n));
  if (!x.allFinite()) throw mechsim::core::InvalidInputError(std::string(what) + " is not finite");
}

}  // namespace

CrankBranch crankBranch(const mechsim::Branch& branch) {
  if (branch.empty()) return CrankBranch::above;
  if (branch.size() != 1 || (branch[0] != 0 && branch[0] != 1))
    throw mechsim::core::InvalidInputError("branch of 'crank' must be one entry, 0 (above) or 1 (below)");
  return static_cast<CrankBranch>(branch[0]);
}

SliderCrankMechanism::SliderCrankMechanism() {
  auto& d = description_;
  d.name = "slider_crank";
  for (const auto& c : kCoordinates) {
    const bool actuated = std::string(c.name) == "crank.theta";
    d.positionCoordinates.push_back({c.name, c.unit, actuated});
    d.velocityCoordinates.push_back({c.name, c.rateUnit, actuated});
  }
  d.taskCoordinates = {{"slider.x", "m", false}};
  d.efforts = {{"crank.tau", "N.m", true}};
  d.externalLoads = {{"slider.force", "N", false}};
  d.branchNames = {"crank"};
  d.parameterSets = {"default"};
  rebuild(Parameters{});
}

void SliderCrankMechanism::rebuild(const Parameters& p) {
  auto model = std::make_unique<SliderCrank>(p);  // validates before anything changes
  dae_ = std::make_unique<mechsim::sdk::GglDaeModel>(*model);
  model_ = std::move(model);
  visuals_ = slider_crank::visuals(p);
}

Outcome SliderCrankMechanism::useParameterSet(const std::string& name) noexcept {
  return guardOutcome("useParameterSet", [&] {
    if (name != "default") throw mechsim::core::InvalidInputError("unknown parameter set '" + name + "' (known: default)");
    rebuild(Parameters{});
  });
}

Outcome SliderCrankMechanism::setParameter(const std::string& name, double value) noexcept {
  return guardOutcome("setParameter", [&] {
    Parameters p = model_->parameters();
    std::string known;
    for (const auto& e : parameterTable()) {
      if (name == e.name) {
        p.*e.member = value;
        rebuild(p);
        return;
      }
      known += (known.empty() ? "" : ", ") + std::string(e.name);
    }
    throw mechsim::core::InvalidInputError("unknown parameter '" + name + "' (known: " + known + ")");
  });
}

Outcome SliderCrankMechanism::inverseKinematics(const mechsim::TaskState& task, const mechsim::Branch& branch,
                                                mechsim::JointState& joints) noexcept {
  return guardOutcome("inverseKinematics", [&] {
    require("task position", task.position, 1);
    require("task velocity", task.velocity, 1);
    require("task acceleration", task.acceleration, 1);
    Eigen::Vector3d q, v, a;
    model_->inverseKinematics(task.position[0], task.velocity[0], task.acceleration[0], crankBranch(branch), q, v, a);
    joints.q = q;
    joints.v = v;
    joints.a = a;
  });
}

Outcome SliderCrankMechanism::forwardKinematics(const mechsim::JointState& joints, mechsim::TaskState& task) noexcept {
  return guardOutcome("forwardKinematics", [&] {
    require("q", joints.q, 3);
    task.position = Eigen::VectorXd::Constant(1, model_->forwardKinematics(joints.q[0]));
    task.velocity.resize(0);
    task.acceleration.resize(0);
  });
}

Outcome SliderCrankMechanism::inverseDynamics(const mechsim::JointState& joints, const Eigen::VectorXd& externalLoad,
                                              mechsim::Efforts& efforts) noexcept {
  return guardOutcome("inverseDynamics", [&] {
    require("q", joints.q, 3);
    require("v", joints.v, 3);
    require("a", joints.a, 3);
    require("external load", externalLoad, 1);
    double torque = 0.0;
    Eigen::Vector2d pin;
    model_->inverseDynamics(joints.q, joints.v, joints.a, externalLoad[0], torque, pin);
    efforts.actuated = Eigen::VectorXd::Constant(1, torque);
    efforts.reactions = pin;
    efforts.reactionNames = {"pin.fx", "pin.fz"};
  });
}

Outcome SliderCrankMechanism::forwardDynamics(const mechsim::JointState& joints, const Eigen::VectorXd& actuated,
                                              const Eigen::VectorXd& externalLoad, Eigen::VectorXd& a) noexcept {
  return guardOutcome("forwardDynamics", [&] {
    require("q", joints.q, 3);
    require("v", joints.v, 3);
    require("actuated efforts", actuated, 1);
    require("external load", externalLoad, 1);
    Eigen::VectorXd lambda;
    dae_->ggl().accelerations(0.0, joints.q, joints.v, Eigen::Vector2d(actuated[0], externalLoad[0]), a, lambda);
  });
}

Outcome SliderCrankMechanism::energy(const mechsim::JointState& joints, double& value) noexcept {
  return guardOutcome("energy", [&] {
    require("q", joints.q, 3);
    require("v", joints.v, 3);
    value = model_->energy(joints.q, joints.v);
  });
}

Outcome SliderCrankMechanism::bodyPoses(const mechsim::JointState& joints, std::vector<mechsim::BodyPose>& poses) noexcept {
  return guardOutcome("bodyPoses", [&] {
    require("q", joints.q, 3);
    slider_crank::bodyPoses(model_->parameters(), joints.q, poses);
  });
}

std::vector<mechsim::TaskState> SliderCrankMechanism::samples() const {
  auto sample = [](double x, double xDot, double xDdot) {
    return mechsim::TaskState{Eigen::VectorXd::Constant(1, x), Eigen::VectorXd::Constant(1, xDot),
                              Eigen::VectorXd::Constant(1, xDdot)};
  };
  // Reachable for the default parameters (b − a, a + b) = (0.2, 0.4) m, then two that are not.
  return {sample(0.30, 0.4, -1.5), sample(0.25, -0.3, 2.0), sample(0.37, 0.1, 0.5),
          sample(0.45, 0.0, 0.0), sample(0.15, 0.0, 0.0)};
}

}  // namespace slider_crank
