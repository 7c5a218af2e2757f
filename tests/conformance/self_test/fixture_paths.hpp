#pragma once
#include <string>

// The file of fixture plugin `name` (e.g. "correct", "wrong_abi").
inline std::string fixturePlugin(const std::string& name) {
  return std::string(MECHSIM_FIXTURE_DIR) + "/libmechsim_conformance_fixture_" + name + ".so";
}
