#pragma once
// The exchange plan: the order in which the master reads outputs and sets inputs so that every
// input is set after the outputs it reads, and every output is read after the inputs it depends on
// at the same instant (VariableInfo::dependsOn). Built per variable, so a component whose output
// depends on state only can close a loop; a cycle of direct feedthrough is an algebraic loop and is
// refused with the cycle named.
#include <cstddef>
#include <string>
#include <vector>

#include "mechsim/component.hpp"

namespace mechsim::host {

// One scalar connection: output (fromInstance, fromRef) drives input (toInstance, toRef).
struct Link {
  std::size_t fromInstance;
  ValueRef fromRef;
  std::size_t toInstance;
  ValueRef toRef;
  std::string where;  // file:line of the connection it comes from
};

struct ExchangeAction {
  enum class Type { getOutputs, setInputs, exitInitialization };
  Type type;
  std::size_t instance;
  std::vector<ValueRef> refs;     // getOutputs/setInputs: the variables
  std::vector<std::size_t> slots; // the value buffer entry of each ref
  VariableType valueType = VariableType::float64;  // of every ref (one batch per instance and type)
};

struct ExchangePlan {
  std::size_t slotCount = 0;  // one slot per connected output
  // Run once at the start time: the same order, with each component's exitInitialization just before
  // its outputs are first read (so it initialises from the inputs set so far) and the rest at the end.
  std::vector<ExchangeAction> initialization;
  // Run after every communication step.
  std::vector<ExchangeAction> step;
};

// `names[i]` is instance i's name and `infos[i]` its ComponentInfo. Throws HostError on a cycle.
ExchangePlan planExchange(const std::vector<std::string>& names, const std::vector<const ComponentInfo*>& infos,
                          const std::vector<Link>& links);

}  // namespace mechsim::host
