#include "mechsim/rus6_plugin/inverse_dynamics_component.hpp"

#include "mechsim/core/error.hpp"
#include "mechsim/rus6/thesis_trajectory.hpp"

namespace mechsim::rus6_plugin {

namespace {

rus6::DynamicsResult zeroResult() {
  rus6::DynamicsResult r;
  for (auto& leg : r.legs) leg.F5 = leg.M5 = leg.F8 = leg.M8 = leg.F9 = Eigen::Vector3d::Zero();
  return r;
}

}  // namespace

InverseDynamicsComponent::InverseDynamicsComponent()
    : Rus6Component(kKind, kDescription, {"f_t", "m_t"}),
      task_{rus6::thesisStartPose(), rus6::Vector6d::Zero(), rus6::Vector6d::Zero()},
      result_(zeroResult()) {
  asEnumeration(addParameter("formulation", &formulation_, "inverse dynamics formulation"),
                {{"production", 0, "the production path (rus6.md §6.3)"},
                 {"thesis", 1, "the thesis's 78x78 Newton-Euler system (rus6.md §6.2)"}});
  asEnumeration(addParameter("u_moment_axis", &uAxis_, "U-joint moment axis"),
                {{"correct", 0, "y7"}, {"thesis", 1, "y8 (formulation thesis only)"}});
  for (int level = 0; level < 3; ++level) declareTaskInput(level, task_[level]);
  addInput("tool.f_t", &load_.force, "N", "tool force along world -z at R_p + Qp l_t (rus6.md §4.3)");
  addInput("tool.m_t", &load_.moment, "N.m", "tool moment along world -z (rus6.md §4.3)");
  const std::vector<ValueRef> inputs = allInputs();
  std::vector<ValueRef> tau;
  for (int i = 0; i < rus6::kLegs; ++i)
    tau.push_back(addOutput("leg" + std::to_string(i + 1) + ".tau", &result_.tau[i], "N.m",
                            "actuator torque t^i about +x4", sdk::dependsOn(inputs)));
  addPort("tau", Causality::output, tau);
  // Reactions, world components (rus6.md §6 sign conventions).
  const std::pair<const char*, Eigen::Vector3d rus6::LegReactions::*> reactions[] = {
      {"F5_w", &rus6::LegReactions::F5}, {"M5_w", &rus6::LegReactions::M5}, {"F8_w", &rus6::LegReactions::F8},
      {"M8_w", &rus6::LegReactions::M8}, {"F9_w", &rus6::LegReactions::F9}};
  for (int i = 0; i < rus6::kLegs; ++i)
    for (const auto& [name, member] : reactions)
      for (int c = 0; c < 3; ++c)
        addLocal("leg" + std::to_string(i + 1) + "." + name + "." + "xyz"[c], &(result_.legs[i].*member)[c],
                 name[0] == 'F' ? "N" : "N.m", "joint reaction, world components (rus6.md §6)");
}

void InverseDynamicsComponent::onEnterInitialization(double tolerance, double startTime, double stopTime) {
  Rus6Component::onEnterInitialization(tolerance, startTime, stopTime);
  if (uAxis_ == 1 && formulation_ == 0)
    throw core::InvalidInputError("parameter 'u_moment_axis' = thesis needs 'formulation' = thesis (78x78 system)");
  thesis_ = std::make_unique<rus6::ThesisDynamics>(uAxis_ == 1 ? rus6::UMomentAxis::thesis : rus6::UMomentAxis::correct);
}

void InverseDynamicsComponent::evaluateOutputs() {
  const rus6::PlatformMotion m = rus6::platformMotionFromZyz(task_[0], task_[1], task_[2]);
  rus6::inverseKinematics(model(), m, branch(), rus6::IkLevel::acceleration, ik_);
  if (formulation_ == 1) {
    thesis_->solve(model(), ik_, load_, result_);
  } else {
    rus6::inverseDynamics(model(), ik_, load_, result_);
  }
}

}  // namespace mechsim::rus6_plugin
