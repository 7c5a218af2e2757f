#pragma once
// rrrur3.inverse_dynamics: desired platform pose/velocity/acceleration (Z-Y-Z) and the external load
// → the six actuator torques (τ76, τ98 per chain) by IK and the reduced 18×18 formulation of the
// Newton–Euler equations (rrrur3.md §6.4): the same loads as the thesis's 78×78 system with the chain
// reactions eliminated, so it gives the 78×78 torques (to 1e-10, V13) at a fraction of its LU.
//
// Optional task-space PD (computed torque): with gains kp, kd > 0 and the measured platform state
// connected (plant outputs position, orientation (quaternion w,x,y,z), velocity, angular_velocity),
// the commanded platform acceleration is A_d + kd (V_d − V) + kp e, with e = (p_d − p, rotation
// vector of R_d Rᵀ) — no Euler angles are recovered from the measured R (rrrur3.md §8.6). Without gains
// the torque is the feedforward ID (statics when the desired rates are zero).
#include "mechsim/rrrur3/reduced_statics.hpp"
#include "mechsim/rrrur3_plugin/rrrur3_component.hpp"

namespace mechsim::rrrur3_plugin {

class InverseDynamicsComponent final : public Rrrur3Component {
 public:
  static constexpr const char* kKind = "rrrur3.inverse_dynamics";
  static constexpr const char* kDescription =
      "rrrur3 inverse dynamics (Newton-Euler, reduced 18x18) with optional task-space PD on the measured platform";
  InverseDynamicsComponent();

 private:
  void onEnterInitialization(double, double, double) override;
  void evaluateOutputs() override;
  void step(double, double) override {}

  double kp_ = 0.0, kd_ = 0.0;
  std::array<double, 13> measured_{};  // position 3, quaternion 4 (w first), velocity 3, angular velocity 3
  std::array<double, 6> torque_{}, feedforward_{};
  double positionError_ = 0.0, orientationError_ = 0.0;
};

}  // namespace mechsim::rrrur3_plugin
