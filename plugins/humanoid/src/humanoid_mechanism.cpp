#include "mechsim/humanoid_plugin/humanoid_mechanism.hpp"

#include "mechsim/core/error.hpp"
#include "mechsim/core/rotations.hpp"
#include "mechsim/core/tree_energy.hpp"
#include "mechsim/core/tree_kinematics.hpp"
#include "mechsim/humanoid/visuals.hpp"
#include "mechsim/humanoid/zyz.hpp"
#include "mechsim/humanoid_plugin/humanoid_component.hpp"
#include "mechsim/humanoid_plugin/joint_variables.hpp"
#include "mechsim/humanoid_plugin/parameter_table.hpp"
#include "mechsim/sdk/guard.hpp"

namespace mechsim::humanoid_plugin {

namespace {

using humanoid::kJoints;
using humanoid::kNq;
using humanoid::kNv;
constexpr int kTask = 26;
const char* kFrames[] = {"pelvis", "left.foot", "right.foot"};

// Frame i (pelvis, left foot, right foot) of a task state: pose from ZYZ, ω and α from ZYZ rates.
humanoid::FrameMotion frameFromTask(const TaskState& t, int i) {
  const Eigen::Vector3d zyz = t.position.segment<3>(6 * i + 3), rate = t.velocity.segment<3>(6 * i + 3),
                        acc = t.acceleration.segment<3>(6 * i + 3);
  humanoid::FrameMotion f;
  f.Q = core::zyzToMatrix(zyz);
  f.position = t.position.segment<3>(6 * i);
  f.velocity = t.velocity.segment<3>(6 * i);
  f.acceleration = t.acceleration.segment<3>(6 * i);
  f.omega = core::zyzRatesToAngularVelocity(zyz, rate);
  f.alpha = core::zyzToAngularAcceleration(zyz, rate, acc);
  return f;
}

}  // namespace

HumanoidMechanism::HumanoidMechanism() : parameters_(parameterSets().make("default")) {
  MechanismDescription& d = description_;
  d.name = "humanoid";
  for (const char* c : {"pelvis.qw", "pelvis.qx", "pelvis.qy", "pelvis.qz"}) d.positionCoordinates.push_back({c, "1", false});
  for (const char* c : {"pelvis.x", "pelvis.y", "pelvis.z"}) d.positionCoordinates.push_back({c, "m", false});
  for (const char* c : {"pelvis.wx", "pelvis.wy", "pelvis.wz"}) d.velocityCoordinates.push_back({c, "rad/s", false});
  for (const char* c : {"pelvis.vx", "pelvis.vy", "pelvis.vz"}) d.velocityCoordinates.push_back({c, "m/s", false});
  for (const std::string& j : jointNames()) {
    // Every joint takes a torque; a locked toe's adds to its locking reaction (humanoid.md §11.1).
    d.positionCoordinates.push_back({j, "rad", true});
    d.velocityCoordinates.push_back({j, "rad", true});
    d.efforts.push_back({j + ".tau", "N.m", true});
  }
  for (auto& v : d.velocityCoordinates)
    if (v.unit == "rad") v.unit = "rad/s";
  for (const char* f : kFrames) {
    for (const char* c : {".x", ".y", ".z"}) d.taskCoordinates.push_back({std::string(f) + c, "m", false});
    for (const char* c : {".phi", ".theta", ".psi"}) d.taskCoordinates.push_back({std::string(f) + c, "rad", false});
  }
  for (std::size_t j = 14; j < jointNames().size(); ++j) d.taskCoordinates.push_back({jointNames()[j], "rad", true});
  d.branchNames = {"left leg", "right leg"};
  d.parameterSets = parameterSets().names();
  rebuild();
}

void HumanoidMechanism::rebuild() {
  model_ = std::make_unique<humanoid::HumanoidModel>(parameters_);
  ik_ = std::make_unique<humanoid::LegIk>(*model_);
  id_ = std::make_unique<humanoid::HumanoidInverseDynamics>(*model_);
  dae_ = std::make_unique<HumanoidDaeModel>(*model_, stance_);
  data_ = std::make_unique<core::TreeData>(model_->tree());
  visuals_ = humanoid::visuals(*model_);
}

Outcome HumanoidMechanism::bodyPoses(const JointState& joints, std::vector<BodyPose>& poses) noexcept {
  return sdk::guardOutcome("humanoid bodyPoses", [&] { humanoid::bodyPoses(*model_, *data_, joints.q, poses); });
}

Outcome HumanoidMechanism::useParameterSet(const std::string& name) noexcept {
  return sdk::guardOutcome("humanoid useParameterSet", [&] {
    parameters_ = parameterSets().make(name);
    rebuild();
  });
}

Outcome HumanoidMechanism::setParameter(const std::string& name, double value) noexcept {
  return sdk::guardOutcome("humanoid setParameter", [&] {
    if (name == "mechanism.stance") {
      if (value != 0 && value != 1) throw core::InvalidInputError("mechanism.stance must be 0 (left) or 1 (right)");
      stance_ = value == 0 ? humanoid::Side::left : humanoid::Side::right;
    } else {
      humanoid::HumanoidParameters p = parameters_;
      p.set(name, value);
      parameters_ = p;
    }
    rebuild();
  });
}

void HumanoidMechanism::checkSizes(const JointState& j, bool withRates, bool withAccelerations) const {
  if (j.q.size() != kNq || (withRates && j.v.size() != kNv) || (withAccelerations && j.a.size() != kNv))
    throw core::InvalidInputError("humanoid: joint state needs q (29), v (28), a (28); got " + std::to_string(j.q.size()) +
                                  ", " + std::to_string(j.v.size()) + ", " + std::to_string(j.a.size()));
}

Outcome HumanoidMechanism::inverseKinematics(const TaskState& task, const Branch& branch, JointState& joints) noexcept {
  return sdk::guardOutcome("humanoid inverseKinematics", [&] {
    if (task.position.size() != kTask || task.velocity.size() != kTask || task.acceleration.size() != kTask)
      throw core::InvalidInputError("humanoid IK: task position, velocity and acceleration need 26 entries each");
    for (std::size_t i = 0; i < branch.size(); ++i)
      if (branch[i] != 0)
        throw core::InvalidInputError("humanoid IK: " + description_.branchNames[std::min<std::size_t>(i, 1)] +
                                      ": only branch 0 exists (knee theta_76 >= 0, cos theta_54 >= 0, cos theta_109 >= 0)");
    humanoid::IkTarget t;
    t.pelvis = frameFromTask(task, 0);
    t.foot[0] = frameFromTask(task, 1);
    t.foot[1] = frameFromTask(task, 2);
    t.upperQ = task.position.tail<8>();
    t.upperV = task.velocity.tail<8>();
    t.upperA = task.acceleration.tail<8>();
    ik_->solve(t, humanoid::IkLevel::acceleration, joints.q, joints.v, joints.a);
  });
}

Outcome HumanoidMechanism::forwardKinematics(const JointState& joints, TaskState& task) noexcept {
  std::string warning;
  Outcome o = sdk::guardOutcome("humanoid forwardKinematics", [&] {
    checkSizes(joints, false, false);
    core::forwardKinematics(model_->tree(), *data_, joints.q);
    task.position.resize(kTask);
    const int bodies[] = {0, model_->leg(humanoid::Side::left).toes, model_->leg(humanoid::Side::right).toes};
    for (int i = 0; i < 3; ++i) {
      const auto k = static_cast<std::size_t>(bodies[i]);
      Eigen::Vector3d point = data_->p[k];
      if (i > 0) {
        const humanoid::LegPoints p = humanoid::legPoints(*model_, *data_, static_cast<humanoid::Side>(i - 1));
        point = parameters_.ikFootPoint == humanoid::FootPoint::ankle ? p.ankle : p.toeCg;
      }
      const humanoid::ZyzAngles z = humanoid::matrixToZyzInterface(data_->R[k], parameters_.zyzSingularTol);
      if (z.degenerate && warning.empty()) warning = "humanoid forwardKinematics: " + humanoid::zyzWarning(kFrames[i], z);
      task.position.segment<3>(6 * i) = point;
      task.position.segment<3>(6 * i + 3) = z.angles;
    }
    task.position.tail<8>() = joints.q.tail<8>();
  });
  if (o && !warning.empty()) return Outcome::failure(warning, Status::warning);
  return o;
}

Outcome HumanoidMechanism::inverseDynamics(const JointState& joints, const Eigen::VectorXd& externalLoad,
                                           Efforts& efforts) noexcept {
  return sdk::guardOutcome("humanoid inverseDynamics", [&] {
    checkSizes(joints, true, true);
    if (externalLoad.size() != 0) throw core::InvalidInputError("humanoid: no external loads are declared");
    const bool stance[2] = {stance_ == humanoid::Side::left, stance_ == humanoid::Side::right};
    humanoid::InverseDynamicsResult r;
    id_->compute(joints.q, joints.v, joints.a, stance, r);
    efforts.actuated = r.tau;
    const humanoid::ContactWrench& w = r.foot[static_cast<int>(stance_)];
    efforts.reactions.resize(12);
    efforts.reactions << r.baseResidual, w.moment, w.force;
    efforts.reactionNames = {"base_residual.nx", "base_residual.ny", "base_residual.nz", "base_residual.fx",
                             "base_residual.fy", "base_residual.fz", "ground.nx", "ground.ny", "ground.nz",
                             "ground.fx", "ground.fy", "ground.fz"};
  });
}

Outcome HumanoidMechanism::forwardDynamics(const JointState& joints, const Eigen::VectorXd& actuated,
                                           const Eigen::VectorXd& externalLoad, Eigen::VectorXd& a) noexcept {
  return sdk::guardOutcome("humanoid forwardDynamics", [&] {
    checkSizes(joints, true, false);
    if (actuated.size() != kJoints || externalLoad.size() != 0)
      throw core::InvalidInputError("humanoid forwardDynamics: needs 22 efforts and no external loads");
    dae_->accelerations(joints, actuated, a);
  });
}

Outcome HumanoidMechanism::energy(const JointState& joints, double& value) noexcept {
  return sdk::guardOutcome("humanoid energy", [&] {
    checkSizes(joints, true, false);
    core::forwardKinematics(model_->tree(), *data_, joints.q, joints.v);
    value = core::kineticEnergy(model_->tree(), *data_) + core::potentialEnergy(model_->tree(), *data_);
  });
}

std::vector<TaskState> HumanoidMechanism::samples() const {
  // Left foot at rest (it is the welded stance foot of the checks), pelvis tilted and moving, right
  // foot swinging; orientations away from the ZYZ singularity θ = 0. The last sample puts the right
  // foot 1.2 m below the hip, beyond the leg's reach of 0.804 m.
  auto make = [](double s) {
    TaskState t;
    t.position = Eigen::VectorXd::Zero(kTask);
    t.velocity = Eigen::VectorXd::Zero(kTask);
    t.acceleration = Eigen::VectorXd::Zero(kTask);
    t.position.head<6>() << 0.02 * s, 0.01, 0.80, 0.3, 0.08, -0.25;
    t.velocity.head<6>() << 0.4, 0.05 * s, -0.02, 0.1, 0.2, -0.1;
    t.acceleration.head<6>() << -0.5, 0.1, 0.05, 0.3, -0.2, 0.1;
    t.position.segment<6>(6) << 0.12, 0.2107, 0.085, 0.4, 0.05, -0.4;
    t.position.segment<6>(12) << -0.10 + 0.05 * s, -0.2107, 0.13, -0.3, 0.06, 0.3;
    t.velocity.segment<6>(12) << 0.8, 0.0, 0.3, 0.2, -0.1, 0.1;
    t.acceleration.segment<6>(12) << -2.0, 0.1, 1.0, 0.5, 0.2, -0.3;
    t.position.tail<8>() << 0.1 * s, -0.05, 0.2, 0.1, 0.3, -0.2, -0.1, 0.4;
    t.velocity.tail<8>() << 0.2, 0.1, -0.3, 0.2, 0.1, 0.3, -0.2, 0.1;
    t.acceleration.tail<8>() << -0.1, 0.2, 0.3, -0.2, 0.1, -0.3, 0.2, 0.1;
    return t;
  };
  std::vector<TaskState> s = {make(0.0), make(1.0)};
  TaskState far = make(0.0);
  far.position.segment<3>(12) << 0.0, -0.2107, -0.4;
  s.push_back(far);
  return s;
}

}  // namespace mechsim::humanoid_plugin
