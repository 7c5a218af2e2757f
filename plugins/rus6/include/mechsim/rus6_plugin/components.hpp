#pragma once
// The rus6 plugin's components and mechanism (see plugins/rus6/README.md for variables and ports).
#include <memory>

#include "mechsim/component.hpp"
#include "mechsim/mechanism.hpp"

namespace mechsim::rus6_plugin {

std::unique_ptr<Component> makeIkComponent();                // rus6.ik
std::unique_ptr<Component> makeInverseDynamicsComponent();   // rus6.inverse_dynamics
std::unique_ptr<Component> makePlantComponent();             // rus6.plant
std::unique_ptr<Mechanism> makeMechanism();

}  // namespace mechsim::rus6_plugin
