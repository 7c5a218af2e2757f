#pragma once
// What the three components share: declaring the model parameters and reading the branch.
#include <cmath>
#include <string>

#include <cstdint>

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
    asEnumeration(addParameter("branch", &branch_, "assembly branch of the crank"),
                  {{"above", 0, "crank pin above the slider axis"}, {"below", 1, "crank pin below the slider axis"}});
  }
  // An Enumeration: setInt64 admits only its items.
  CrankBranch branch() const { return static_cast<CrankBranch>(static_cast<int>(branch_)); }

  Parameters params_;
  std::int64_t branch_ = 0;
};

}  // namespace slider_crank
