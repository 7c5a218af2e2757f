#include "mechsim/humanoid_plugin/joint_variables.hpp"

namespace mechsim::humanoid_plugin {

const std::vector<std::string>& jointNames() {
  static const std::vector<std::string> names = humanoid::HumanoidModel().jointNames();
  return names;
}

}  // namespace mechsim::humanoid_plugin
