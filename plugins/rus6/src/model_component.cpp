#include "model_component.hpp"

#include <algorithm>
#include <cmath>

#include "mechsim/core/error.hpp"

namespace mechsim::rus6_plugin {

namespace {

const char* const kTask[6] = {"x", "y", "z", "psi", "theta", "phi"};
const char* const kJoints[6] = {"theta5", "theta7", "theta8", "theta10", "theta11", "theta12"};

}  // namespace

ModelComponent::ModelComponent(std::string kind, std::string description, const std::vector<std::string>& excluded)
    : ComponentBase(std::move(kind), std::move(description)) {
  const rus6::Parameters defaults = rus6::parameterSet("default");
  const std::vector<std::string> all = rus6::parameterNames();
  auto listed = [](const std::vector<std::string>& list, const std::string& name) {
    return std::find(list.begin(), list.end(), name) != list.end();
  };
  for (const std::string& name : all) {
    const bool everyLeg = listed(all, "leg1." + name);  // an alias for six per-leg variables: skipped
    if (!everyLeg && !listed(excluded, name)) names_.push_back(name);
  }
  values_.resize(names_.size());
  asEnumeration(addParameter("parameter_set", &parameterSet_, "named parameter set (rus6.md §4.6)"),
                itemsNamed(rus6::parameterSetNames()));
  for (std::size_t k = 0; k < names_.size(); ++k) {
    values_[k] = rus6::getParameter(defaults, names_[k]);
    refs_.push_back(addParameter(names_[k], &values_[k], rus6::parameterUnit(names_[k]),
                                 "rus6 parameter (rus6.md §4); overrides the chosen set when set"));
  }
  asEnumeration(addParameter("assembly_mode", &assemblyMode_, "assembly branch of every leg (rus6.md §5)"),
                {{"A", 0, "cranks outward"}, {"B", 1, "cranks inward"}, {"custom", 2, "leg{i}.sigma per leg"}});
  for (int i = 0; i < rus6::kLegs; ++i) {
    sigma_[i] = i % 2 ? -1 : 1;
    addParameter("leg" + std::to_string(i + 1) + ".sigma", &sigma_[i], "branch sign (+1/-1) for assembly_mode custom");
  }
}

std::vector<std::string> ModelComponent::taskNames(const char* suffix) {
  std::vector<std::string> names;
  for (const char* c : kTask) names.push_back(std::string("platform.") + c + suffix);
  return names;
}

std::vector<std::string> ModelComponent::jointNames(const char* suffix) {
  std::vector<std::string> names;
  for (int i = 1; i <= rus6::kLegs; ++i)
    for (const char* j : kJoints) names.push_back("leg" + std::to_string(i) + "." + j + suffix);
  return names;
}

void ModelComponent::onEnterInitialization(double tolerance, double, double) {
  // parameter_set and assembly_mode are Enumerations: setInt64 admits only their items.
  rus6::Parameters p = rus6::parameterSet(rus6::parameterSetNames()[static_cast<std::size_t>(parameterSet_)]);
  for (std::size_t k = 0; k < names_.size(); ++k)
    if (isExplicitlySet(refs_[k])) rus6::setParameter(p, names_[k], values_[k]);
  if (assemblyMode_ == 0 || assemblyMode_ == 1) {
    branch_ = rus6::assemblyBranch(assemblyMode_ == 0 ? rus6::AssemblyMode::A : rus6::AssemblyMode::B);
  } else {
    for (int i = 0; i < rus6::kLegs; ++i) {
      if (sigma_[i] != 1 && sigma_[i] != -1)
        throw core::InvalidInputError("parameter 'leg" + std::to_string(i + 1) + ".sigma' must be +1 or -1");
      branch_[i] = static_cast<int>(sigma_[i]);
    }
  }
  model_ = std::make_unique<rus6::Model>(p);
  tolerance_ = tolerance;
}

}  // namespace mechsim::rus6_plugin
