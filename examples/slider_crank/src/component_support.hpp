#pragma once
// What the three components share: declaring the model parameters and reading the branch.
#include <cmath>
#include <string>

#include "mechsim/core/error.hpp"
#include "mechsim/sdk/component_base.hpp"
#include "slider_crank.hpp"

namespace slider_crank {

class SliderCrankComponent : public mechsim::sdk::ComponentBase {
 protected:
  using ComponentBase::ComponentBase;

  // Declares the parameters of the table (all, or the geometry only) bound to params_.
  void addModelParameters(bool geometryOnly) {
    for (const auto& e : parameterTable())
      if (e.geometry || !geometryOnly) addParameter(e.name, &(params_.*e.member), e.unit, e.description);
  }
  void addBranchParameter() {
    addParameter("branch", &branch_, "1", "assembly branch of the crank: 0 above the slider axis, 1 below");
  }
  CrankBranch branch() const {
    if (branch_ != 0.0 && branch_ != 1.0)
      throw mechsim::core::InvalidInputError("parameter 'branch' = " + std::to_string(branch_) + " must be 0 or 1");
    return static_cast<CrankBranch>(static_cast<int>(branch_));
  }

  Parameters params_;
  double branch_ = 0.0;
};

}  // namespace slider_crank
