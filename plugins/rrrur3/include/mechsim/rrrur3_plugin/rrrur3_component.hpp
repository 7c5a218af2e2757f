#pragma once
// Shared base of the rrrur3 components: the model parameters as component parameters
// (`parameter_set` first, an Enumeration of the set names; then every chain-wide parameter of
// models/rrrur3 by name as a Float64, e.g. `h65`, `m1`, `g`, and its options `thesis_z57`,
// `platform_cog_at_centre`, `fe_world_fixed` as Booleans), the branch
// codes `chain1.code` … `chain3.code`, and the task-space input ports `pose`, `velocity`,
// `acceleration` (x, y, z in m; α, β, γ = φ, θ, ψ Z-Y-Z in rad, as trajectory.quintic).
//
// The parameters are rrrur3_plugin::parameterTable() (sdk::ModelParameters: one the user set
// overrides the chosen set whatever its value; one never set takes the set's).
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mechsim/rrrur3/inverse_kinematics.hpp"
#include "mechsim/rrrur3/model.hpp"
#include "mechsim/sdk/component_base.hpp"
#include "mechsim/sdk/model_parameters.hpp"

namespace mechsim::rrrur3_plugin {

using rrrur3::JointVector;
using rrrur3::Vector6d;

// "chain1.theta54" … (position), "chain1.omega54" … (velocity), "chain1.alpha54" … (acceleration).
std::string jointName(int chain, int joint, const char* prefix = "theta");
// "chain1.tau76", "chain1.tau98", … in (τ76, τ98) per chain order.
std::string torqueName(int index);

class Rrrur3Component : public sdk::ComponentBase {
 protected:
  Rrrur3Component(std::string kind, std::string description);

  // Declare in this order from the derived constructor.
  void declareModelParameters();
  void declareBranchCodes();
  void declareTaskInputs();  // ports pose, velocity, acceleration
  void declareExternalLoad(); // port external_load: fe.fx … fe.mz (N, N.m), frame 17 by default

  // Builds the model from the parameters; call from onEnterInitialization.
  void buildModel();
  const rrrur3::Model& model() const { return *model_; }
  rrrur3::BranchCodes codes() const;
  rrrur3::PlatformMotion desiredMotion() const;  // from the task inputs
  Vector6d externalLoad() const { return Eigen::Map<const Vector6d>(fe_.data()); }
  std::vector<ValueRef> taskInputRefs_;

 private:
  sdk::ModelParameters<rrrur3::Parameters> parameters_;
  std::array<std::int64_t, rrrur3::kChains> codes_{};
  std::array<double, 18> task_{};  // pose, velocity, acceleration
  std::array<double, 6> fe_{};
  std::unique_ptr<rrrur3::Model> model_;
};

}  // namespace mechsim::rrrur3_plugin
