#pragma once
// A scenario resolved against its plugins (Drake-style diagram): component instances with their
// parameters set, connections expanded to scalar links, the recorded variables, and the exchange
// plan. Building it validates every name, width and causality and throws HostError naming the
// file:line of the offending element. A Diagram owns live component instances and runs once.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "mechsim/component.hpp"
#include "mechsim/fmi/import/imported_fmu.hpp"
#include "mechsim/host/exchange_plan.hpp"
#include "mechsim/host/islands.hpp"
#include "mechsim/host/plugin_loader.hpp"
#include "mechsim/host/scenario.hpp"

namespace mechsim::host {

struct Instance {
  std::string name;
  std::string kind;   // the plugin kind, or "fmu '<file>'" for kind fmu
  std::string where;  // file:line of its definition
  std::shared_ptr<Component> component;
};

struct RecordedVariable {
  std::size_t instance;
  ValueRef ref;
  std::string label;  // CSV header: "comp.var [unit]"
  const VariableInfo* variable;  // its type, and an Enumeration's items (owned by the component)
};

// Which components run in worker processes of their own (host/README.md, "Isolated components").
struct IsolationOptions {
  bool everyComponent = false;  // as if every component said `isolation: process` (`mechsim run --isolate`)
  // s: an isolated component's call that takes longer fails the run and its worker is killed; 0: no
  // limit (a worker that dies is noticed all the same).
  double callTimeout = 0.0;
};

class Diagram {
 public:
  // Components of kind fmu are imported from their files (fmi/import); their loggers write to
  // `fmuLog` (called from the threads that step them) or nowhere if it is empty. Isolated components
  // start their worker processes here; the worker ends with the component.
  static Diagram build(const Scenario& scenario, const PluginRegistry& plugins, const fmi::FmuLog& fmuLog = {},
                       const IsolationOptions& isolation = {});

  const Experiment& experiment() const noexcept { return experiment_; }
  const std::vector<Instance>& instances() const noexcept { return instances_; }
  const std::vector<Link>& links() const noexcept { return links_; }
  const std::vector<RecordedVariable>& recorded() const noexcept { return recorded_; }
  const ExchangePlan& plan() const noexcept { return plan_; }
  const std::vector<Island>& islands() const noexcept { return islands_; }

 private:
  Experiment experiment_;
  std::vector<Instance> instances_;
  std::vector<Link> links_;
  std::vector<RecordedVariable> recorded_;
  ExchangePlan plan_;
  std::vector<Island> islands_;
};

}  // namespace mechsim::host
