#pragma once
// trajectory.gait: the walking-trajectory generator of humanoid.md §9 as a component. Outputs the pelvis
// (point c) and both ankle centres as frames (pose, twist, acceleration; analytic derivatives), the
// stance flags and the step index at the component's time. Options: gait.mode R1/R0, gait.datum
// A1/A2, gait.swing_x_reference, and gait.balanced (lateral sway whose pivot is searched at
// initialisation so that the full-model ZMP stays centred in the stance sole, balance.hpp).
#include <cstdint>
#include <memory>

#include "mechsim/humanoid/gait.hpp"
#include "mechsim/humanoid_plugin/humanoid_component.hpp"

namespace mechsim::humanoid_plugin {

class GaitComponent final : public HumanoidComponent {
 public:
  static constexpr const char* kKind = "trajectory.gait";
  static constexpr const char* kDescription =
      "humanoid walking trajectory (humanoid.md §9): IPM pelvis and cosine ankles, R1/R0, A1/A2, "
      "optional balanced sway";
  GaitComponent();

 private:
  void onEnterInitialization(double tolerance, double startTime, double stopTime) override;
  void evaluateOutputs() override;
  void step(double, double) override {}  // outputs are a function of time only

  // Enumerations (item values 0, 1 in the order of their descriptions).
  std::int64_t mode_ = 0, datum_ = 0, swingReference_ = 0, firstSwing_ = 0;
  std::int64_t nSteps_ = 2;
  bool balanced_ = false;
  humanoid::GaitParameters p_;
  std::unique_ptr<humanoid::Gait> gait_;
  FrameVariables pelvis_, foot_[2];
  bool stance_[2] = {false, false};
  std::int64_t step_ = 0;
  double swayPivot_ = 0;
};

}  // namespace mechsim::humanoid_plugin
