#include "mechsim/rrrur3_plugin/rrrur3_mechanism.hpp"

#include <memory>

#include "mechsim/core/rotations.hpp"
#include "mechsim/rrrur3/forward_dynamics.hpp"
#include "mechsim/rrrur3/inverse_dynamics.hpp"
#include "mechsim/rrrur3/thesis_trajectory.hpp"
#include "mechsim/rrrur3/visuals.hpp"
#include "mechsim/rrrur3_plugin/parameter_table.hpp"
#include "mechsim/rrrur3_plugin/rrrur3_component.hpp"
#include "mechsim/sdk/ggl_dae_model.hpp"
#include "mechsim/sdk/guard.hpp"

namespace mechsim::rrrur3_plugin {

namespace {

using namespace rrrur3;

JointVector fixed18(const Eigen::VectorXd& v, const char* what) {
  if (v.size() != 18) throw core::InvalidInputError(std::string(what) + " must have 18 entries");
  return v;
}

Vector6d fixed6(const Eigen::VectorXd& v, const char* what) {
  if (v.size() == 0) return Vector6d::Zero();
  if (v.size() != 6) throw core::InvalidInputError(std::string(what) + " must have 6 entries (or none)");
  return v;
}

}  // namespace

// The DAE of rrrur3.md §8.3 with the external load held at the mechanism's fe.* parameters.
class ClosedLoopDae {
 public:
  ClosedLoopDae(const Model& model, const Vector6d& fe) : system_(model), dae_(system_) { system_.setExternalLoad(fe); }
  const DaeModel* model() const noexcept { return &dae_; }

 private:
  ClosedLoopSystem system_;
  sdk::GglDaeModel dae_;
};

Rrrur3Mechanism::Rrrur3Mechanism()
    : parameters_(parameterSets().make("default")), model_(std::make_unique<Model>(parameters_)), visuals_(rrrur3::visuals(*model_)) {
  d_.name = "rrrur3";
  for (int k = 0; k < 18; ++k) {
    const bool actuated = k % 6 == 1 || k % 6 == 2;
    d_.positionCoordinates.push_back({jointName(k / 6, k % 6, "theta"), "rad", actuated});
    d_.velocityCoordinates.push_back({jointName(k / 6, k % 6, "omega"), "rad/s", actuated});
  }
  for (const char* c : {"x", "y", "z"}) d_.taskCoordinates.push_back({std::string("platform.") + c, "m", false});
  for (const char* c : {"alpha", "beta", "gamma"}) d_.taskCoordinates.push_back({std::string("platform.") + c, "rad", false});
  for (int k = 0; k < 6; ++k) d_.efforts.push_back({torqueName(k), "N.m", true});
  for (const char* c : {"fx", "fy", "fz"}) d_.externalLoads.push_back({std::string("fe.") + c, "N", false});
  for (const char* c : {"mx", "my", "mz"}) d_.externalLoads.push_back({std::string("fe.") + c, "N.m", false});
  d_.branchNames = {"chain1", "chain2", "chain3"};
  d_.parameterSets = parameterSets().names();
}

Outcome Rrrur3Mechanism::useParameterSet(const std::string& name) noexcept {
  return sdk::guardOutcome("useParameterSet", [&] { rebuild(parameterSets().make(name)); });
}

Outcome Rrrur3Mechanism::setParameter(const std::string& name, double value) noexcept {
  return sdk::guardOutcome("setParameter", [&] {
    if (name.rfind("fe.", 0) == 0) {
      const std::vector<std::string> fe = {"fe.fx", "fe.fy", "fe.fz", "fe.mx", "fe.my", "fe.mz"};
      const auto it = std::find(fe.begin(), fe.end(), name);
      if (it == fe.end() || !std::isfinite(value)) throw core::InvalidInputError("unknown or non-finite '" + name + "'");
      fe_[it - fe.begin()] = value;
      dae_.reset();
      return;
    }
    Parameters p = parameters_;
    p.set(name, value);
    rebuild(p);
  });
}

Outcome Rrrur3Mechanism::inverseKinematics(const TaskState& task, const Branch& branch, JointState& joints) noexcept {
  return sdk::guardOutcome("inverseKinematics", [&] {
    BranchCodes codes{0, 0, 0};
    if (!branch.empty()) {
      if (branch.size() != 3) throw core::InvalidInputError("branch must list 3 codes (chain1..chain3) or none");
      for (int i = 0; i < 3; ++i) codes[i] = branch[i];
    }
    const Vector6d pose = fixed6(task.position, "task position");
    if (task.position.size() != 6) throw core::InvalidInputError("task position must have 6 entries");
    const PlatformMotion m = motionFromTask(pose, fixed6(task.velocity, "task velocity"),
                                            fixed6(task.acceleration, "task acceleration"));
    const JointVector q = rrrur3::inverseKinematics(*model_, m.pose, codes);
    const JointVector qd = velocityIk(*model_, q, m.twist());
    joints.q = q;
    joints.v = qd;
    joints.a = accelerationIk(*model_, q, qd, m.accelerations());
  });
}

Outcome Rrrur3Mechanism::forwardKinematics(const JointState& joints, TaskState& task) noexcept {
  return sdk::guardOutcome("forwardKinematics", [&] {
    const JointVector q = fixed18(joints.q, "q");
    const auto frames = allFrames(*model_, q);
    if (const double phi = closureResidual(frames).cwiseAbs().maxCoeff(); phi > 1e-9)
      throw core::InvalidInputError("joint positions do not close the loops (|Phi| = " + std::to_string(phi) + ")");
    const Eigen::Vector3d angles = core::matrixToZyz(frames[0].R17);  // throws near theta = 0
    task.position.resize(6);
    task.position << frames[0].P, angles;
    if (joints.v.size() == 18) {
      const Vector6d twist = chainJacobian(frames[0]) * joints.v.head(6);
      task.velocity.resize(6);
      task.velocity << twist.head<3>(), core::angularVelocityToZyzRates(angles, twist.tail<3>());
    }
  });
}

Outcome Rrrur3Mechanism::inverseDynamics(const JointState& joints, const Eigen::VectorXd& load, Efforts& efforts) noexcept {
  return sdk::guardOutcome("inverseDynamics", [&] {
    const JointVector q = fixed18(joints.q, "q");
    const JointVector v = joints.v.size() ? fixed18(joints.v, "v") : JointVector::Zero();
    const JointVector a = joints.a.size() ? fixed18(joints.a, "a") : JointVector::Zero();
    const NewtonEulerSolution& s = rrrur3::inverseDynamics(*model_, solver_, q, v, a, fixed6(load, "external load"));
    efforts.actuated = s.tau;
    efforts.reactions = s.reactions();
    efforts.reactionNames = NewtonEulerSolution::reactionNames();
  });
}

Outcome Rrrur3Mechanism::forwardDynamics(const JointState& joints, const Eigen::VectorXd& actuated, const Eigen::VectorXd& load, Eigen::VectorXd& a) noexcept {
  return sdk::guardOutcome("forwardDynamics", [&] {
    ClosedLoopSystem system(*model_);
    system.setExternalLoad(fixed6(load, "external load"));
    if (actuated.size() != 6) throw core::InvalidInputError("actuated efforts must have 6 entries");
    a = forwardAccelerations(*model_, system, fixed18(joints.q, "q"), fixed18(joints.v, "v"), actuated);
  });
}

Outcome Rrrur3Mechanism::energy(const JointState& joints, double& value) noexcept {
  return sdk::guardOutcome("energy", [&] {
    value = ClosedLoopSystem(*model_).energy(fixed18(joints.q, "q"), fixed18(joints.v, "v"));
  });
}

const DaeModel* Rrrur3Mechanism::dae() noexcept {
  try {
    if (!dae_) dae_ = std::make_unique<ClosedLoopDae>(*model_, fe_);
    return dae_->model();
  } catch (...) {
    return nullptr;
  }
}

Outcome Rrrur3Mechanism::bodyPoses(const JointState& joints, std::vector<BodyPose>& poses) noexcept {
  return sdk::guardOutcome("bodyPoses", [&] { rrrur3::bodyPoses(*model_, fixed18(joints.q, "q"), poses); });
}

std::vector<TaskState> Rrrur3Mechanism::samples() const {
  std::vector<TaskState> s;
  const core::QuinticPoseTrajectory path = thesisTrajectory();
  for (double t : {0.0, 0.8, 1.6, 2.2, 2.6}) {  // θ > 3°: FK's Z-Y-Z angles (β ≥ 0) are those of IK
    const core::PoseTrajectoryPoint p = path.at(t);
    s.push_back({p.position, p.velocity, p.acceleration});
  }
  Vector6d far, aside;
  far << 0.0, 0.0, 0.60, 0.0, 0.0, 0.0;    // above the reach of links 2 and 3 (UnreachableReach)
  aside << 0.5, 0.0, 0.2, 0.0, 0.0, 0.0;   // beside chain 1's 3R plane (UnreachableUPlane)
  s.push_back({far, Vector6d::Zero(), Vector6d::Zero()});
  s.push_back({aside, Vector6d::Zero(), Vector6d::Zero()});
  return s;
}

void Rrrur3Mechanism::rebuild(const Parameters& p) {
  auto model = std::make_unique<Model>(p);  // validates before anything changes
  dae_.reset();
  model_ = std::move(model);
  visuals_ = rrrur3::visuals(*model_);
  parameters_ = p;
}

Rrrur3Mechanism::~Rrrur3Mechanism() = default;

}  // namespace mechsim::rrrur3_plugin
