#pragma once
// The two FMI versions' components: each resolves the functions it needs from the binary and
// instantiates; throws FmuError (the folder and the binary are released with the exception).
#include <memory>

#include "fmu_component.hpp"

namespace mechsim::fmi {

std::unique_ptr<Component> makeFmu3Component(FmuComponent::Context context, FmuDescription description,
                                             TemporaryFolder folder, SharedObject binary);
std::unique_ptr<Component> makeFmu2Component(FmuComponent::Context context, FmuDescription description,
                                             TemporaryFolder folder, SharedObject binary);

}  // namespace mechsim::fmi
