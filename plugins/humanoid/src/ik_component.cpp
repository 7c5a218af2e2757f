#include "mechsim/humanoid_plugin/ik_component.hpp"

#include "mechsim/core/tree_kinematics.hpp"

namespace mechsim::humanoid_plugin {

IkComponent::IkComponent() : HumanoidComponent(kKind, kDescription) {
  declareModelParameters();
  // Start values: the R1/A1 stance at rest (pelvis c 0.74 m above the ankle centres, feet flat under
  // the hips), so that an unconnected instance initialises.
  pelvis_.pose[6] = 0.825;
  for (int s = 0; s < 2; ++s) {
    foot_[s].pose[5] = s == 0 ? 0.2107 : -0.2107;
    foot_[s].pose[6] = 0.085;
  }
  declareFrame("pelvis", "pelvis", Causality::input, pelvis_, "pelvis point c");
  declareFrame("left.foot", "left.foot", Causality::input, foot_[0], "left foot point (ik.foot_point), toes frame");
  declareFrame("right.foot", "right.foot", Causality::input, foot_[1], "right foot point (ik.foot_point), toes frame");
  const auto& names = jointNames();
  std::vector<ValueRef> upper[3];
  // Value references in humanoid.md §5 order: all positions, then all rates, then all accelerations.
  for (std::size_t j = 0; j < 8; ++j)
    upper[0].push_back(addInput(names[14 + j] + ".in", &upperQ_[j], "rad", "upper-body joint angle, passed through"));
  for (std::size_t j = 0; j < 8; ++j)
    upper[1].push_back(addInput(names[14 + j] + ".in.dot", &upperV_[j], "rad/s", "upper-body joint rate, passed through"));
  for (std::size_t j = 0; j < 8; ++j)
    upper[2].push_back(
        addInput(names[14 + j] + ".in.ddot", &upperA_[j], "rad/s2", "upper-body joint acceleration, passed through"));
  addPort("upper", Causality::input, upper[0]);
  addPort("upper_rates", Causality::input, upper[1]);
  addPort("upper_accelerations", Causality::input, upper[2]);

  const std::vector<ValueRef> in = allInputs();
  std::vector<ValueRef> q, v, a;
  for (std::size_t j = 0; j < names.size(); ++j)
    q.push_back(addOutput(names[j], &joints_.q[j], "rad", "joint angle", sdk::dependsOn(in)));
  for (std::size_t j = 0; j < names.size(); ++j)
    v.push_back(addOutput(names[j] + ".dot", &joints_.v[j], "rad/s", "joint rate", sdk::dependsOn(in)));
  for (std::size_t j = 0; j < names.size(); ++j)
    a.push_back(addOutput(names[j] + ".ddot", &joints_.a[j], "rad/s2", "joint acceleration", sdk::dependsOn(in)));
  addPort("joints", Causality::output, q);
  addPort("joint_rates", Causality::output, v);
  addPort("joint_accelerations", Causality::output, a);
  static const char* pointNames[] = {"hip", "knee", "ankle", "sole", "toe_cg"};
  static const char* pointWhat[] = {"hip centre H", "knee K", "ankle centre A", "sole point S", "toe CoM p (R_p)"};
  for (int s = 0; s < 2; ++s)
    for (int k = 0; k < 5; ++k)
      for (int c = 0; c < 3; ++c)
        addOutput(std::string(s == 0 ? "left." : "right.") + pointNames[k] + "." + "xyz"[c],
                  &points_[static_cast<std::size_t>(15 * s + 3 * k + c)], "m", std::string(pointWhat[k]) + " (world)",
                  sdk::dependsOn(in));
}

void IkComponent::onEnterInitialization(double, double, double) {
  model_ = std::make_unique<humanoid::HumanoidModel>(modelParameters());
  ik_ = std::make_unique<humanoid::LegIk>(*model_);
  data_ = std::make_unique<core::TreeData>(model_->tree());
}

void IkComponent::evaluateOutputs() {
  humanoid::IkTarget t;
  t.pelvis = toMotion(pelvis_, "pelvis");
  t.foot[0] = toMotion(foot_[0], "left.foot");
  t.foot[1] = toMotion(foot_[1], "right.foot");
  for (int j = 0; j < 8; ++j) {
    t.upperQ[j] = upperQ_[static_cast<std::size_t>(j)];
    t.upperV[j] = upperV_[static_cast<std::size_t>(j)];
    t.upperA[j] = upperA_[static_cast<std::size_t>(j)];
  }
  ik_->solve(t, humanoid::IkLevel::acceleration, q_, v_, a_);
  for (int j = 0; j < humanoid::kJoints; ++j) {
    const auto k = static_cast<std::size_t>(j);
    joints_.q[k] = q_[7 + j];
    joints_.v[k] = v_[6 + j];
    joints_.a[k] = a_[6 + j];
  }
  core::forwardKinematics(model_->tree(), *data_, q_);
  for (humanoid::Side s : {humanoid::Side::left, humanoid::Side::right}) {
    const humanoid::LegPoints p = humanoid::legPoints(*model_, *data_, s);
    const Eigen::Vector3d* pts[] = {&p.hip, &p.knee, &p.ankle, &p.sole, &p.toeCg};
    for (int k = 0; k < 5; ++k)
      for (int c = 0; c < 3; ++c) points_[static_cast<std::size_t>(15 * static_cast<int>(s) + 3 * k + c)] = (*pts[k])[c];
  }
}

}  // namespace mechsim::humanoid_plugin
