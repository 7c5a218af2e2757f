#pragma once
// The 22 joints of humanoid.md §5 (ν 6 … 27) as three variable groups: angles `<joint>` (port `joints`),
// rates `<joint>.dot` (`joint_rates`) and accelerations `<joint>.ddot` (`joint_accelerations`).
#include <array>
#include <string>
#include <vector>

#include "mechsim/humanoid/humanoid_model.hpp"

namespace mechsim::humanoid_plugin {

// Joint names in ν order, e.g. "left.hip_pitch" (independent of any model instance).
const std::vector<std::string>& jointNames();

struct JointVariables {
  std::array<double, humanoid::kJoints> q{}, v{}, a{};
};

}  // namespace mechsim::humanoid_plugin
