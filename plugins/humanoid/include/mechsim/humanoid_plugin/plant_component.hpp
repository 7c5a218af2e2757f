#pragma once
// humanoid.plant: forward dynamics (humanoid.md §11) as a component. Input: the 22 joint torques
// `<joint>.tau` (held over each step). The initial state (q, ν at t0) comes from the `init.*` inputs, read
// once at exitInitialization (connect them to the gait and the IK; the outputs declare a dependence on them
// so that the master sets them first) and projected onto the constraints (init.*_projection say by
// how much). Each doStep continues IDA across the change of the held torques (core
// DaeIntegrator::continueAcrossJump) and integrates to t + h, switching the support (and restarting
// IDA consistently) at the step boundaries.
// Outputs of the state: pelvis frame, ZYZ angles and rates, joints and rates, stance flags,
// constraint residual, |quat| − 1, energy, last impact velocity. At the ZYZ singularity
// (|sin θ_c| < zyz.singular_tol, humanoid.md §7; the thesis's upright pelvis) ψ = 0, the ZYZ rates are NaN
// and the status is a warning naming the pelvis: at exitInitialization, and at each step that
// enters the singularity (not again while the pelvis stays there). Outputs of the state and the torques (feedthrough: the
// weld force is algebraic): the stance ground wrench about S, the ZMP (zmp.defined = 0 without a
// normal force) and the weld flags.
#include <cstdint>
#include <memory>
#include <string>

#include "mechsim/humanoid/forward_dynamics.hpp"
#include "mechsim/humanoid_plugin/humanoid_component.hpp"
#include "mechsim/humanoid_plugin/joint_variables.hpp"
#include "mechsim/sdk/solver_statistics.hpp"

namespace mechsim::humanoid_plugin {

class PlantComponent final : public HumanoidComponent {
 public:
  static constexpr const char* kKind = "humanoid.plant";
  static constexpr const char* kDescription =
      "humanoid forward dynamics (humanoid.md §11): joint torques -> joint and pelvis states, ground wrench, "
      "ZMP, monitors";
  PlantComponent();

 private:
  void onEnterInitialization(double tolerance, double startTime, double stopTime) override;
  void onExitInitialization() override;
  void step(double currentTime, double stepSize) override;
  std::vector<double> saveInternalState() const override;
  void restoreInternalState(const std::vector<double>& values) override;
  void evaluateOutputs() override;  // the weld wrench, ZMP and flags under the current torques
  void updateStateOutputs();  // after each change of the state
  std::string zyzSingularWarning() const;  // why the ZYZ rates are NaN (humanoid.md §7)
  Eigen::VectorXd torques() const;

  double rtol_ = 1e-7, atol_ = 1e-7, stepTime_ = 0.5;
  std::int64_t contactMode_ = 0, firstStance_ = 0;  // Enumerations
  double jacobianReuse_ = sdk::kPlantJacobianReuse;
  std::array<double, humanoid::kJoints> tau_{};
  FrameVariables initPelvis_;
  JointVariables init_;
  FrameVariables pelvis_;
  std::array<double, 3> zyz_{}, zyzRates_{};
  JointVariables joints_;
  std::array<double, 6> wrench_{};
  ContactMonitors monitors_;
  bool stance_[2] = {false, false};
  double residual_ = 0, normError_ = 0, energy_ = 0, impact_ = 0;
  bool zmpDefined_ = true;
  double initVelocityProjection_ = 0, initPositionProjection_ = 0;

  std::unique_ptr<humanoid::HumanoidModel> model_;
  std::unique_ptr<humanoid::HumanoidForwardDynamics> fd_;
  std::unique_ptr<core::TreeData> data_;
  double t0_ = 0.0;
  sdk::SolverStatistics solver_;
};

}  // namespace mechsim::humanoid_plugin
