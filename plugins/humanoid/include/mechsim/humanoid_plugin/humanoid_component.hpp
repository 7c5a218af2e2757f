#pragma once
// HumanoidComponent: what every humanoid component shares: the model parameters (a named parameter
// set plus the scalar keys of humanoid.md §6.6 as Float64 parameters, the choices among them as
// Enumerations) and the variable groups of a moving frame (pose, twist, acceleration), so that gait,
// IK, inverse dynamics and plant name them alike.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mechsim/humanoid/leg_ik.hpp"
#include "mechsim/sdk/component_base.hpp"
#include "mechsim/sdk/model_parameters.hpp"

namespace mechsim::humanoid_plugin {

// A frame's variables: pose [qw, qx, qy, qz, x, y, z] (scalar-first quaternion, point position),
// twist [ωx, ωy, ωz, vx, vy, vz] and its rate (world frame).
struct FrameVariables {
  std::array<double, 7> pose{1, 0, 0, 0, 0, 0, 0};
  std::array<double, 6> twist{}, twistRate{};
};

// The balance monitors of the inverse dynamics and the plant: the ZMP (world), the weld flags
// (true = holds, false = would not hold in reality) and the sole margin.
struct ContactMonitors {
  std::array<double, 3> zmp{};
  bool normalPositive = true, copInsideSole = true, withinFriction = true, holds = true;
  // The smallest distance of a stance foot's centre of pressure from its sole's nearest edge [m]:
  // negative outside; 0 (no margin left) where a CoP is undefined, as outputs stay finite.
  double soleMargin = 0.0;
  // The ZMP, the three flags and the margin (−∞: undefined); holds = all three flags.
  void set(const Eigen::Vector3d& zmpPoint, bool normal, bool inside, bool friction, double margin);
};

// FrameVariables ↔ FrameMotion. The quaternion is normalised; one of norm below 1e-6 is refused
// naming `what`.
humanoid::FrameMotion toMotion(const FrameVariables& frame, const std::string& what);
void fromMotion(const humanoid::FrameMotion& motion, FrameVariables& frame);

class HumanoidComponent : public sdk::ComponentBase {
 protected:
  HumanoidComponent(std::string kind, std::string description);

  // Declares `parameter_set` and the model keys of humanoid_plugin::parameterTable(); call it first.
  void declareModelParameters();
  // The chosen set with every key the user set written over it, whatever its value. Throws
  // InvalidInputError naming the key.
  humanoid::HumanoidParameters modelParameters() const;

  // Declares `<prefix>.qw … <prefix>.z` (port `<port>`), `<prefix>.wx … .vz` (port `<port>_rate`)
  // and, if withAcceleration, `<prefix>.wx.dot … .vz.dot` (port `<port>_acc`) as inputs or outputs;
  // returns the value references in that order. Outputs depend on `dependsOn`.
  std::vector<ValueRef> declareFrame(const std::string& prefix, const std::string& port, Causality causality,
                                     FrameVariables& frame, const std::string& what,
                                     const std::vector<ValueRef>& dependsOn = {}, bool withAcceleration = true);
  // Declares port `zmp` (`zmp.x`, `.y`, `.z`) and `weld.normal_positive`, `weld.cop_inside_sole`,
  // `weld.within_friction`, `weld.holds`, in that order, as outputs depending on `dependsOn`. The
  // descriptions of the ZMP and of the normal-force flag are the caller's (whose ZMP, which threshold).
  void declareContactMonitors(ContactMonitors& monitors, const std::string& zmpDescription,
                              const std::string& normalDescription, const std::vector<ValueRef>& dependsOn);

 private:
  sdk::ModelParameters<humanoid::HumanoidParameters> parameters_;
};

}  // namespace mechsim::humanoid_plugin
