#include "mechsim/rus6_plugin/rus6_component.hpp"

#include "mechsim/core/error.hpp"
#include "mechsim/rus6_plugin/parameter_table.hpp"

namespace mechsim::rus6_plugin {

namespace {

const char* const kTask[6] = {"x", "y", "z", "psi", "theta", "phi"};
const char* const kJoints[6] = {"theta5", "theta7", "theta8", "theta10", "theta11", "theta12"};

}  // namespace

Rus6Component::Rus6Component(std::string kind, std::string description, const std::vector<std::string>& excluded)
    : ComponentBase(std::move(kind), std::move(description)),
      parameters_(parameterTable().without(excluded), parameterSets()) {
  parameters_.declare(*this, "named parameter set (rus6.md §4.6)");
  asEnumeration(addParameter("assembly_mode", &assemblyMode_, "assembly branch of every leg (rus6.md §5)"),
                {{"A", 0, "cranks outward"}, {"B", 1, "cranks inward"}, {"custom", 2, "leg{i}.sigma per leg"}});
  for (int i = 0; i < rus6::kLegs; ++i) {
    sigma_[i] = i % 2 ? -1 : 1;
    addParameter("leg" + std::to_string(i + 1) + ".sigma", &sigma_[i], "branch sign (+1/-1) for assembly_mode custom");
  }
}

std::vector<std::string> Rus6Component::taskNames(const char* suffix) {
  std::vector<std::string> names;
  for (const char* c : kTask) names.push_back(std::string("platform.") + c + suffix);
  return names;
}

std::vector<std::string> Rus6Component::jointNames(const char* suffix) {
  std::vector<std::string> names;
  for (int i = 1; i <= rus6::kLegs; ++i)
    for (const char* j : kJoints) names.push_back("leg" + std::to_string(i) + "." + j + suffix);
  return names;
}

std::vector<ValueRef> Rus6Component::declareTaskInput(int level, rus6::Vector6d& task) {
  const Level& l = kLevels[level];
  const auto names = taskNames(l.suffix);
  std::vector<ValueRef> refs;
  for (int c = 0; c < 6; ++c)
    refs.push_back(addInput(names[c], &task[c], c < 3 ? l.length : l.angle, "platform task coordinate (Z-Y-Z angles)"));
  addPort(l.taskPort, Causality::input, refs);
  return refs;
}

void Rus6Component::onEnterInitialization(double tolerance, double, double) {
  const rus6::Parameters p = parameters_.resolve(*this);
  // assembly_mode is an Enumeration: setInt64 admits only its items.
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
