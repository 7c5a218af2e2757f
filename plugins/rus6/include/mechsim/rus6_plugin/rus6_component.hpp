#pragma once
// Rus6Component: what every rus6 component shares — the `parameter_set` index (host/README.md
// convention: 0 = default, 1 = thesis), every model parameter by its rus6 name (per-leg values as
// leg{i}.<name>), the assembly branch (`assembly_mode` 0 = A, 1 = B, 2 = custom with leg{i}.sigma),
// and the validated Model built from them on enterInitialization.
//
// The model parameters are rus6_plugin::parameterTable() (sdk::ModelParameters: one the user set
// overrides the chosen set whatever its value; one never set takes the set's).
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mechsim/rus6/inverse_kinematics.hpp"
#include "mechsim/rus6/joint_space.hpp"
#include "mechsim/sdk/component_base.hpp"
#include "mechsim/sdk/model_parameters.hpp"

namespace mechsim::rus6_plugin {

class Rus6Component : public sdk::ComponentBase {
 protected:
  // `excluded`: model parameters this kind takes as inputs instead (e.g. the tool loads).
  Rus6Component(std::string kind, std::string description, const std::vector<std::string>& excluded = {});

  void onEnterInitialization(double tolerance, double startTime, double stopTime) override;

  const rus6::Model& model() const { return *model_; }
  const rus6::Branch& branch() const noexcept { return branch_; }
  // Position, rate and acceleration level of the task and joint variables: the name suffix and the
  // units of lengths and angles.
  struct Level {
    const char* suffix;
    const char* length;
    const char* angle;
    const char* taskPort;
  };
  static constexpr Level kLevels[3] = {{"", "m", "rad", "pose"},
                                       {"_dot", "m/s", "rad/s", "velocity"},
                                       {"_ddot", "m/s2", "rad/s2", "acceleration"}};
  // The platform inputs or outputs (x, y, z, psi, theta, phi) and their rates, as variable names.
  static std::vector<std::string> taskNames(const char* suffix);
  static std::vector<std::string> jointNames(const char* suffix);
  // Declares the input port of a level (pose, velocity or acceleration: platform.x ... platform.phi
  // with the level's suffix) bound to `task`; returns its value references.
  std::vector<ValueRef> declareTaskInput(int level, rus6::Vector6d& task);
  double tolerance() const noexcept { return tolerance_; }

 private:
  sdk::ModelParameters<rus6::Parameters> parameters_;
  std::int64_t assemblyMode_ = 0;
  std::array<std::int64_t, rus6::kLegs> sigma_{};
  std::unique_ptr<rus6::Model> model_;
  rus6::Branch branch_{};
  double tolerance_ = 0;
};

}  // namespace mechsim::rus6_plugin
