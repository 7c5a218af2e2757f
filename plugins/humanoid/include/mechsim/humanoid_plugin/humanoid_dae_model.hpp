#pragma once
// The humanoid's DaeModel (interfaces/mechanism.hpp) for one support phase: the GGL DAE of
// HumanoidSystem with the stance foot welded where consistentInitialValues finds it (the Mechanism
// contract has no schedule; the plant component and HumanoidForwardDynamics switch the support).
#include "mechsim/humanoid/humanoid_system.hpp"
#include "mechsim/mechanism.hpp"
#include "mechsim/sdk/ggl_dae_model.hpp"

namespace mechsim::humanoid_plugin {

// Holds the system so that it is built before the GglDaeModel base that refers to it.
struct HumanoidSystemHolder {
  mutable humanoid::HumanoidSystem system;  // its weld target follows the last joint state given
};

class HumanoidDaeModel final : private HumanoidSystemHolder, public sdk::GglDaeModel {
 public:
  HumanoidDaeModel(const humanoid::HumanoidModel& model, humanoid::Side stance);

  // Instantaneous accelerations with the stance foot welded where it is (Mechanism::forwardDynamics).
  void accelerations(const JointState& joints, const Eigen::VectorXd& u, Eigen::VectorXd& a) const;

 private:
  // Welds the stance foot at its pose in `joints` (before the KKT accelerations and weld forces).
  void anchorAt(const JointState& joints) const override;

  const humanoid::HumanoidModel& model_;
  humanoid::Side stance_;
};

}  // namespace mechsim::humanoid_plugin
