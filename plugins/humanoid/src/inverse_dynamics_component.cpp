#include "mechsim/humanoid_plugin/inverse_dynamics_component.hpp"

#include <algorithm>
#include <cmath>

#include "mechsim/core/error.hpp"

namespace mechsim::humanoid_plugin {

InverseDynamicsComponent::InverseDynamicsComponent()
    : HumanoidComponent(kKind, kDescription), q_(humanoid::kNq), v_(humanoid::kNv), a_(humanoid::kNv) {
  declareModelParameters();
  asEnumeration(addParameter("id.method", &method_, "inverse dynamics algorithm"),
                {{"noc", 0, "natural orthogonal complement (thesis)"}, {"rnea", 1, "recursive Newton-Euler"}});
  asEnumeration(addParameter("id.base_acceleration", &baseAcceleration_, "pelvis acceleration"),
                {{"input", 0, "the pelvis acceleration of the input"},
                 {"stance_weld", 1, "the one that keeps the stance foot welded (single support)"}});
  declareFrame("pelvis", "pelvis", Causality::input, pelvis_, "pelvis point c");
  const auto& names = jointNames();
  std::vector<ValueRef> q, v, a;
  // Value references in humanoid.md §5 order: all positions, then all rates, then all accelerations.
  for (std::size_t j = 0; j < names.size(); ++j) q.push_back(addInput(names[j], &joints_.q[j], "rad", "joint angle"));
  for (std::size_t j = 0; j < names.size(); ++j) v.push_back(addInput(names[j] + ".dot", &joints_.v[j], "rad/s", "joint rate"));
  for (std::size_t j = 0; j < names.size(); ++j)
    a.push_back(addInput(names[j] + ".ddot", &joints_.a[j], "rad/s2", "joint acceleration"));
  addPort("joints", Causality::input, q);
  addPort("joint_rates", Causality::input, v);
  addPort("joint_accelerations", Causality::input, a);
  addPort("stance", Causality::input,
          {addInput("left.stance", &stance_[0], "true if the left foot is in stance"),
           addInput("right.stance", &stance_[1], "true if the right foot is in stance")});

  const std::vector<ValueRef> in = allInputs();
  std::vector<ValueRef> tau, base;
  for (std::size_t j = 0; j < names.size(); ++j)
    tau.push_back(addOutput(names[j] + ".tau", &tau_[j], "N.m", "joint torque on the child body about +axis",
                            sdk::dependsOn(in)));
  addPort("tau", Causality::output, tau);
  static const char* wrenchNames[] = {"nx", "ny", "nz", "fx", "fy", "fz"};
  for (int i = 0; i < 6; ++i)
    base.push_back(addOutput(std::string("base_residual.") + wrenchNames[i],
                             &baseResidual_[static_cast<std::size_t>(i)], i < 3 ? "N.m" : "N",
                             "base rows b[0:6] (moment about c; force); ignored in thesis mode", sdk::dependsOn(in)));
  addPort("base_residual", Causality::output, base);
  for (int s = 0; s < 2; ++s) {
    std::vector<ValueRef> w;
    for (int i = 0; i < 6; ++i)
      w.push_back(addOutput(std::string(s ? "right" : "left") + ".ground." + wrenchNames[i],
                            &wrench_[static_cast<std::size_t>(6 * s + i)], i < 3 ? "N.m" : "N",
                            "physical-mode ground wrench on the foot (moment about the sole point S; force; world)",
                            sdk::dependsOn(in)));
    addPort(std::string(s ? "right" : "left") + ".ground", Causality::output, w);
  }
  declareContactMonitors(monitors_, "ZMP = centre of pressure of the stance foot (world)",
                         "true if the stance normal force is > 0", in);
  addOutput(
      "zmp.defined", &zmpDefined_,
      "true if a ZMP exists (some stance foot has a normal force > contact.min_normal_force); false: zmp.* is the "
      "mean stance sole point S (the pelvis point c on the ground without a stance foot), not a ZMP",
      sdk::dependsOn(in));
}

void InverseDynamicsComponent::onEnterInitialization(double, double, double) {
  // id.method and id.base_acceleration are Enumerations: setInt64 admits only their items.
  const humanoid::HumanoidParameters p = modelParameters();
  const auto method = method_ == 0 ? humanoid::IdMethod::noc : humanoid::IdMethod::rnea;
  model_ = std::make_unique<humanoid::HumanoidModel>(p);
  id_ = std::make_unique<humanoid::HumanoidInverseDynamics>(*model_, method);
  weld_ = std::make_unique<humanoid::StanceWeld>(*model_);
  if (p.idMode == humanoid::IdMode::thesis) {
    if (baseAcceleration_ == 1)
      throw core::InvalidInputError("id.base_acceleration = stance_weld needs physical mode (id.mode = physical)");
    humanoid::HumanoidParameters physical = p;
    physical.idMode = humanoid::IdMode::physical;
    physicalModel_ = std::make_unique<humanoid::HumanoidModel>(physical);
    physicalId_ = std::make_unique<humanoid::HumanoidInverseDynamics>(*physicalModel_, method);
  }
}

void InverseDynamicsComponent::evaluateOutputs() {
  const humanoid::FrameMotion c = toMotion(pelvis_, "pelvis");
  const Eigen::Quaterniond quat(c.Q);
  q_.head<4>() << quat.w(), quat.x(), quat.y(), quat.z();
  q_.segment<3>(4) = c.position;
  v_.head<3>() = c.omega;
  v_.segment<3>(3) = c.velocity;
  a_.head<3>() = c.alpha;
  a_.segment<3>(3) = c.acceleration;
  for (int j = 0; j < humanoid::kJoints; ++j) {
    const auto k = static_cast<std::size_t>(j);
    q_[7 + j] = joints_.q[k];
    v_[6 + j] = joints_.v[k];
    a_[6 + j] = joints_.a[k];
  }
  if (baseAcceleration_ == 1) {
    if (stance_[0] == stance_[1])
      throw core::InvalidInputError("id.base_acceleration = stance_weld needs exactly one stance foot");
    weld_->setBaseAcceleration(q_, v_, stance_[0] ? humanoid::Side::left : humanoid::Side::right, a_);
  }
  id_->compute(q_, v_, a_, stance_, result_);
  if (physicalId_) physicalId_->compute(q_, v_, a_, stance_, physical_);
  const humanoid::InverseDynamicsResult& ground = physicalId_ ? physical_ : result_;
  // Double support, no support or a lifting foot: a status warning (humanoid.md §10.4), outputs still valid.
  if (!ground.warning.empty()) warn(ground.warning);
  for (int j = 0; j < humanoid::kJoints; ++j) tau_[static_cast<std::size_t>(j)] = result_.tau[j];
  for (int i = 0; i < 6; ++i) baseResidual_[static_cast<std::size_t>(i)] = result_.baseResidual[i];
  bool normal = true, inside = true, friction = true;
  double margin = INFINITY;
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), zmp = Eigen::Vector3d::Zero(), soles = Eigen::Vector3d::Zero();
  int active = 0;
  for (int s = 0; s < 2; ++s) {
    const humanoid::ContactWrench& w = ground.foot[s];
    for (int i = 0; i < 3; ++i) {
      wrench_[static_cast<std::size_t>(6 * s + i)] = w.moment[i];
      wrench_[static_cast<std::size_t>(6 * s + 3 + i)] = w.force[i];
    }
    if (!w.active) continue;
    normal = normal && w.normalPositive;
    inside = inside && w.copInsideSole;
    friction = friction && w.withinFriction;
    margin = std::min(margin, w.soleMargin);
    ++active;
    soles += w.cop;  // = S where the CoP is undefined
    // Centre of pressure of all stance feet: the force-weighted CoPs (the single CoP in single support).
    if (w.copDefined) {
      zmp += w.force.z() * w.cop;
      f += w.force;
    }
  }
  zmpDefined_ = f.z() > 0;
  if (zmpDefined_) zmp /= f.z();
  else if (active > 0) zmp = soles / active;
  else zmp << q_.segment<2>(4), 0.0;
  monitors_.set(zmp, normal, inside, friction, active > 0 ? margin : -INFINITY);
}

}  // namespace mechsim::humanoid_plugin
