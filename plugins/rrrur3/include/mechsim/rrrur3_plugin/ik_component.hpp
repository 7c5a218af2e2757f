#pragma once
// rrrur3.ik: platform pose/velocity/acceleration (Z-Y-Z) → all 18 joint positions, velocities and
// accelerations on the chosen branch codes (closed form, rrrur3.md §5). Stateless, direct feedthrough.
#include "mechsim/rrrur3_plugin/rrrur3_component.hpp"

namespace mechsim::rrrur3_plugin {

class IkComponent final : public Rrrur3Component {
 public:
  static constexpr const char* kKind = "rrrur3.ik";
  static constexpr const char* kDescription = "rrrur3 closed-form inverse kinematics (position, velocity, acceleration)";
  IkComponent();

 private:
  void onEnterInitialization(double, double, double) override { buildModel(); }
  void evaluateOutputs() override;
  void step(double, double) override {}

  std::array<double, 54> joints_{};  // q, q̇, q̈ (chain-major)
};

}  // namespace mechsim::rrrur3_plugin
