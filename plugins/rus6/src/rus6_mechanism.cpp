#include "mechsim/rus6_plugin/rus6_mechanism.hpp"

#include <cmath>
#include <sstream>

#include "mechsim/core/ggl_dae.hpp"
#include "mechsim/rus6/energy.hpp"
#include "mechsim/rus6/forward_dynamics.hpp"
#include "mechsim/rus6/inverse_dynamics.hpp"
#include "mechsim/rus6/joint_space.hpp"
#include "mechsim/rus6/thesis_trajectory.hpp"
#include "mechsim/rus6/visuals.hpp"
#include "mechsim/rus6_plugin/parameter_table.hpp"
#include "mechsim/sdk/ggl_dae_model.hpp"
#include "mechsim/sdk/guard.hpp"

namespace mechsim::rus6_plugin {

namespace {

using rus6::IkLevel;
using rus6::IkSolution;
using rus6::Model;
constexpr int kJ = rus6::kJointCoordinates;

MechanismDescription makeDescription() {
  MechanismDescription d;
  d.name = "rus6";
  const char* joints[6] = {"theta5", "theta7", "theta8", "theta10", "theta11", "theta12"};
  for (int i = 1; i <= rus6::kLegs; ++i) {
    const std::string leg = "leg" + std::to_string(i);
    for (int j = 0; j < 6; ++j) {
      d.positionCoordinates.push_back({leg + "." + joints[j], "rad", j == 0});
      d.velocityCoordinates.push_back({leg + "." + joints[j] + "_dot", "rad/s", j == 0});
    }
    d.efforts.push_back({leg + ".tau", "N.m", true});
    d.branchNames.push_back(leg);
  }
  for (const char* c : {"x", "y", "z"}) d.taskCoordinates.push_back({std::string("platform.") + c, "m", false});
  for (const char* c : {"psi", "theta", "phi"}) d.taskCoordinates.push_back({std::string("platform.") + c, "rad", false});
  d.externalLoads = {{"tool.f_t", "N", false}, {"tool.m_t", "N.m", false}};
  d.parameterSets = parameterSets().names();
  return d;
}

rus6::ToolLoad loadOf(const Eigen::VectorXd& externalLoad, const rus6::Parameters& p) {
  if (externalLoad.size() == 0) return rus6::toolLoadOf(p);
  if (externalLoad.size() != 2 || !externalLoad.allFinite())
    throw core::InvalidInputError("rus6: external load must be (f_t, m_t), finite");
  return {externalLoad[0], externalLoad[1]};
}

rus6::Vector6d taskPart(const Eigen::VectorXd& x, const char* what) {
  if (x.size() == 0) return rus6::Vector6d::Zero();
  if (x.size() != 6) throw core::InvalidInputError(std::string("rus6: task ") + what + " must have 6 entries");
  return x;
}


}  // namespace

// Holds the system so that it is built before the GglDaeModel base that refers to it.
struct SystemHolder {
  rus6::ForwardDynamicsSystem system;
};

// The DaeModel view of the forward-dynamics system (y: 85 components), with μ scaled by 1e-4 in y
// (GglDaeOptions::driftMultiplierScale says why). The joint state of the Mechanism contract has
// all 36 joint angles; the system's q has the 18 crank and rod angles and the platform's pose, so
// the state goes through the IK of the platform motion the joints imply.
class Rus6Dae final : private SystemHolder, public sdk::GglDaeModel {
 public:
  explicit Rus6Dae(const Model& model)
      : SystemHolder{rus6::ForwardDynamicsSystem(model, rus6::toolLoadOf(model.parameters()))},
        GglDaeModel(system, options()) {}

 private:
  static sdk::GglDaeOptions options() {
    sdk::GglDaeOptions o;
    o.driftMultiplierScale = 1e-4;
    return o;
  }
  void systemState(const JointState& joints, Eigen::VectorXd& q, Eigen::VectorXd& v) const override {
    const Model& model = system.model();
    IkSolution ik;
    rus6::inverseKinematics(model, rus6::platformFromJoints(model, joints.q, joints.v, {}),
                            rus6::branchOfJoints(model, joints.q), joints.v.size() ? IkLevel::velocity : IkLevel::position, ik);
    Eigen::VectorXd vdot;
    rus6::ForwardDynamicsSystem::pack(ik, q, v, vdot);
  }
  void jointStateOf(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& vdot,
                    JointState& joints) const override {
    IkSolution s;
    system.unpack(q, v, vdot, s);
    joints.q = rus6::jointVector(s, 0);
    joints.v = rus6::jointVector(s, 1);
    joints.a = rus6::jointVector(s, 2);
  }
};

Rus6Mechanism::Rus6Mechanism() : description_(makeDescription()), parameters_(parameterSets().make("default")) {
  rebuild();
}

Rus6Mechanism::~Rus6Mechanism() = default;

Outcome Rus6Mechanism::useParameterSet(const std::string& name) noexcept {
  return sdk::guardOutcome("rus6 useParameterSet", [&] {
    parameters_ = parameterSets().make(name);
    rebuild();
  });
}

Outcome Rus6Mechanism::setParameter(const std::string& name, double value) noexcept {
  return sdk::guardOutcome("rus6 setParameter", [&] {
    rus6::Parameters changed = parameters_;
    rus6::setParameter(changed, name, value);
    rus6::validate(changed);  // keep the old set if the new one is refused
    parameters_ = changed;
    rebuild();
  });
}

Outcome Rus6Mechanism::inverseKinematics(const TaskState& task, const Branch& branch, JointState& joints) noexcept {
  return sdk::guardOutcome("rus6 inverseKinematics", [&] {
    if (task.position.size() != 6) throw core::InvalidInputError("rus6: task position must have 6 entries");
    const IkLevel level = task.acceleration.size() ? IkLevel::acceleration
                          : task.velocity.size()   ? IkLevel::velocity
                                                   : IkLevel::position;
    rus6::inverseKinematics(*model_,
                            rus6::platformMotionFromZyz(task.position, taskPart(task.velocity, "velocity"),
                                                        taskPart(task.acceleration, "acceleration")),
                            branchOf(branch), level, ik_);
    joints.q = rus6::jointVector(ik_, 0);
    joints.v = level >= IkLevel::velocity ? rus6::jointVector(ik_, 1) : Eigen::VectorXd();
    joints.a = level >= IkLevel::acceleration ? rus6::jointVector(ik_, 2) : Eigen::VectorXd();
  });
}

Outcome Rus6Mechanism::forwardKinematics(const JointState& joints, TaskState& task) noexcept {
  return sdk::guardOutcome("rus6 forwardKinematics", [&] {
    const IkLevel level = joints.a.size() && joints.v.size() ? IkLevel::acceleration
                          : joints.v.size()                  ? IkLevel::velocity
                                                             : IkLevel::position;
    const rus6::TaskVectors t = rus6::taskFromPlatform(
        rus6::platformFromJoints(*model_, joints.q, joints.v, level == IkLevel::acceleration ? joints.a : Eigen::VectorXd()),
        level, parameters_.eps.epsS);
    task.position = t.pose;
    task.velocity = level >= IkLevel::velocity ? Eigen::VectorXd(t.rates) : Eigen::VectorXd();
    task.acceleration = level >= IkLevel::acceleration ? Eigen::VectorXd(t.accelerations) : Eigen::VectorXd();
  });
}

Outcome Rus6Mechanism::inverseDynamics(const JointState& joints, const Eigen::VectorXd& externalLoad, Efforts& efforts) noexcept {
  return sdk::guardOutcome("rus6 inverseDynamics", [&] {
    solveJoints(joints, IkLevel::acceleration);
    rus6::DynamicsResult r;
    rus6::inverseDynamics(*model_, ik_, loadOf(externalLoad, parameters_), r);
    efforts.actuated = r.tau;
    efforts.reactions.resize(15 * rus6::kLegs);
    efforts.reactionNames.clear();
    const char* names[5] = {"F5_w", "M5_w", "F8_w", "M8_w", "F9_w"};
    for (int i = 0; i < rus6::kLegs; ++i) {
      const rus6::LegReactions& l = r.legs[i];
      efforts.reactions.segment<15>(15 * i) << l.F5, l.M5, l.F8, l.M8, l.F9;
      for (const char* n : names)
        for (const char* c : {"x", "y", "z"})
          efforts.reactionNames.push_back("leg" + std::to_string(i + 1) + "." + n + "." + c);
    }
  });
}

Outcome Rus6Mechanism::forwardDynamics(const JointState& joints, const Eigen::VectorXd& actuated, const Eigen::VectorXd& externalLoad, Eigen::VectorXd& a) noexcept {
  return sdk::guardOutcome("rus6 forwardDynamics", [&] {
    if (actuated.size() != rus6::kLegs || !actuated.allFinite())
      throw core::InvalidInputError("rus6: forward dynamics needs 6 finite actuator torques");
    solveJoints(joints, IkLevel::velocity);
    const rus6::ForwardDynamicsSystem system(*model_, loadOf(externalLoad, parameters_));
    const core::GglDae dae(system);
    Eigen::VectorXd q, v, vdot, lambda;
    rus6::ForwardDynamicsSystem::pack(ik_, q, v, vdot);
    dae.accelerations(0.0, q, v, actuated, vdot, lambda);
    rus6::PlatformMotion m = ik_.platform;
    m.a = vdot.segment<3>(rus6::ForwardDynamicsSystem::kPlatform);
    m.alpha = m.Q * vdot.segment<3>(rus6::ForwardDynamicsSystem::kQuaternion);
    rus6::inverseKinematics(*model_, m, rus6::branchOfJoints(*model_, joints.q), IkLevel::acceleration, ik_);
    a = rus6::jointVector(ik_, 2);
  });
}

Outcome Rus6Mechanism::energy(const JointState& joints, double& value) noexcept {
  return sdk::guardOutcome("rus6 energy", [&] {
    solveJoints(joints, IkLevel::velocity);
    value = rus6::mechanismEnergy(*model_, ik_).total();
  });
}

const DaeModel* Rus6Mechanism::dae() noexcept {
  if (!dae_) {
    try {
      dae_ = std::make_unique<Rus6Dae>(*model_);
    } catch (const std::exception&) {
      return nullptr;  // the set is refused for forward dynamics (rus6.md §7.6), e.g. 'thesis'
    }
  }
  return dae_.get();
}

Outcome Rus6Mechanism::bodyPoses(const JointState& joints, std::vector<BodyPose>& poses) noexcept {
  return sdk::guardOutcome("rus6 bodyPoses", [&] { rus6::bodyPoses(*model_, joints.q, poses); });
}

std::vector<TaskState> Rus6Mechanism::samples() const {
  std::vector<TaskState> s;
  const core::QuinticPoseTrajectory trajectory = rus6::thesisTrajectory();
  for (double t : {0.0, 2.5, 4.5, 7.5, 10.0}) {
    const core::PoseTrajectoryPoint p = trajectory.at(t);
    s.push_back({p.position, p.velocity, p.acceleration});
  }
  TaskState outOfReach;  // R_p = (0, 0, 0.5): every leg out of reach (rus6.md §10 test 10)
  outOfReach.position = (rus6::Vector6d() << 0, 0, 0.5, 0, 0, 0).finished();
  outOfReach.velocity = outOfReach.acceleration = rus6::Vector6d::Zero();
  s.push_back(outOfReach);
  return s;
}

void Rus6Mechanism::rebuild() {
  dae_.reset();
  model_ = std::make_unique<Model>(parameters_);
  visuals_ = rus6::visuals(*model_);
}

rus6::Branch Rus6Mechanism::branchOf(const Branch& branch) const {
  if (branch.empty()) return rus6::assemblyBranch(rus6::AssemblyMode::A);
  if (branch.size() != rus6::kLegs) throw core::InvalidInputError("rus6: the branch needs one sign per leg (6)");
  rus6::Branch b;
  for (int i = 0; i < rus6::kLegs; ++i) b[i] = branch[i];
  return b;
}

void Rus6Mechanism::solveJoints(const JointState& joints, IkLevel level) {
  const rus6::PlatformMotion m = rus6::platformFromJoints(*model_, joints.q, level >= IkLevel::velocity ? joints.v : Eigen::VectorXd(),
                                                          level >= IkLevel::acceleration ? joints.a : Eigen::VectorXd());
  if (level >= IkLevel::velocity && joints.v.size() != kJ)
    throw core::InvalidInputError("rus6: joint rates (36) are needed");
  rus6::inverseKinematics(*model_, m, rus6::branchOfJoints(*model_, joints.q), level, ik_);
  for (int i = 0; i < rus6::kLegs; ++i) {
    const Eigen::Vector3d d = ik_.legs[i].k.theta - joints.q.segment<3>(6 * i);
    for (int j = 0; j < 3; ++j)
      if (std::abs(std::remainder(d[j], 2 * M_PI)) > 1e-6) {
        std::ostringstream os;
        os << "rus6: joint state not assembled: leg " << i + 1 << " differs from the loop closure by "
           << std::abs(std::remainder(d[j], 2 * M_PI)) << " rad in " << description_.positionCoordinates[6 * i + j].name;
        throw core::InvalidInputError(os.str());
      }
  }
}

}  // namespace mechsim::rus6_plugin
