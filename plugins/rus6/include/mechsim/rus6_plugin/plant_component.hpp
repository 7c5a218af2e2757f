#pragma once
// rus6.plant: actuator torques in; platform pose and rates, all joint states, constraint residuals
// and energy out. The forward-dynamics DAE (rus6.md §7) is integrated by IDA inside doStep with the
// torques held over the step. Outputs depend on the state only (no direct feedthrough).
//
// IDA continues across communication points, across the jump of the held torques there
// (ForwardSimulation::continueAcrossTorqueJump); it is restarted from the state (consistent v̇, λ
// for the current torques, quaternion projected to unit norm) at the first step, after saveState
// and after restoreState, so that a run resumed from a saved state repeats the original bit for bit.
//
// A crank may pass its dead centre in free motion (rus6.md §7.7): the branch sign σ_i then changes,
// and the step that saw it returns a warning naming the leg; the plant never enforces a mode.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "mechsim/rus6/simulation.hpp"
#include "mechsim/rus6_plugin/rus6_component.hpp"
#include "mechsim/sdk/solver_statistics.hpp"

namespace mechsim::rus6_plugin {

class PlantComponent final : public Rus6Component {
 public:
  static constexpr const char* kKind = "rus6.plant";
  static constexpr const char* kDescription =
      "6-RUS forward dynamics (GGL DAE, SUNDIALS IDA): torques -> platform and joint motion";
  PlantComponent();

 private:
  void onEnterInitialization(double tolerance, double startTime, double stopTime) override;
  void onExitInitialization() override;
  void step(double t, double h) override;
  std::vector<double> saveInternalState() const override;
  void restoreInternalState(const std::vector<double>& values) override;
  // Warns (the step's work is kept) naming every leg whose σ_i differs from before the step.
  void reportBranchChanges(const std::array<std::int64_t, rus6::kLegs>& before, double t);
  // Outputs from the integrator's current point.
  void publish();

  using Joints = Eigen::Matrix<double, rus6::kJointCoordinates, 1>;
  rus6::Vector6d startPose_ = (rus6::Vector6d() << 0, 0, 0.3, 0, 0, 0).finished();
  rus6::Vector6d startTwist_ = rus6::Vector6d::Zero();
  double rtol_ = 0, jacobianReuse_ = sdk::kPlantJacobianReuse;
  rus6::Vector6d tau_ = rus6::Vector6d::Zero();
  rus6::Vector6d task_[3] = {rus6::Vector6d::Zero(), rus6::Vector6d::Zero(), rus6::Vector6d::Zero()};
  Eigen::Vector4d quaternion_ = Eigen::Vector4d::Zero();
  Eigen::Vector3d omega_ = Eigen::Vector3d::Zero();
  Joints joints_[2] = {Joints::Zero(), Joints::Zero()};
  rus6::Monitor monitor_;
  double constraintResidual_ = 0;
  Eigen::Matrix<double, 18, 1> lambda_ = Eigen::Matrix<double, 18, 1>::Zero();
  std::array<std::int64_t, rus6::kLegs> sigma_{};
  rus6::Vector6d cosTheta8_ = rus6::Vector6d::Zero();
  sdk::SolverStatistics solver_;
  std::unique_ptr<rus6::ForwardSimulation> sim_;
  mutable bool restartPending_ = false;
  rus6::Vector6d heldTau_ = rus6::Vector6d::Zero();  // the torques of the last step
  Eigen::VectorXd pendingY_;
};

}  // namespace mechsim::rus6_plugin
