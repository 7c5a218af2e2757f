#pragma once
// ComponentBase: the lifecycle state machine, variable table and exception firewall every
// component needs, so a plugin only declares its variables and writes its equations.
//
// A derived class binds each variable to a double member (addParameter/addInput/addOutput/addLocal),
// groups them into ports, and overrides the hooks below. Hooks may throw std::exception: the base
// turns it into Status::error with the message, so nothing escapes across the plugin boundary.
#include <initializer_list>
#include <string>
#include <vector>

#include "mechsim/component.hpp"

namespace mechsim::sdk {

struct SolverStatistics;

class ComponentBase : public Component {
 public:
  ComponentBase(std::string kind, std::string description);

  const ComponentInfo& info() const noexcept final { return info_; }
  Status setReal(const ValueRef* refs, std::size_t count, const double* values) noexcept final;
  Status getReal(const ValueRef* refs, std::size_t count, double* values) noexcept final;
  Status enterInitialization(double tolerance, double startTime, double stopTime) noexcept final;
  Status exitInitialization() noexcept final;
  Status doStep(double currentTime, double stepSize) noexcept final;
  Status terminate() noexcept final;
  Status saveState(ComponentState& state) noexcept final;
  Status restoreState(const ComponentState& state) noexcept final;
  const std::string& lastMessage() const noexcept final { return message_; }

 protected:
  enum class Phase { instantiated, initialization, stepping, terminated, failed };

  ValueRef addParameter(const std::string& name, double* storage, const std::string& unit,
                        const std::string& description, Variability variability = Variability::fixed);
  ValueRef addInput(const std::string& name, double* storage, const std::string& unit,
                    const std::string& description);
  // dependsOn: the inputs this output depends on at the same instant (direct feedthrough).
  ValueRef addOutput(const std::string& name, double* storage, const std::string& unit,
                     const std::string& description, std::vector<ValueRef> dependsOn = {});
  ValueRef addLocal(const std::string& name, double* storage, const std::string& unit,
                    const std::string& description);
  void addPort(const std::string& name, Causality causality, std::vector<ValueRef> elements);
  // Declares IDA's counters as the locals solver.steps, solver.jacobian_evaluations, ...
  void declareSolverStatistics(SolverStatistics& statistics);
  // Every input the component has declared so far (for outputs that depend on all of them).
  std::vector<ValueRef> allInputs() const;
  void setFixedStepSize() { info_.canHandleVariableStepSize = false; }

  // Validates parameters and sets up the model (called once, on enterInitialization).
  virtual void onEnterInitialization(double tolerance, double startTime, double stopTime);
  // Computes initial state from the inputs set during initialization.
  virtual void onExitInitialization() {}
  // Brings feedthrough outputs up to date with the current inputs (called before outputs are read
  // whenever an input changed). Pure state-dependent outputs are set in step().
  virtual void evaluateOutputs() {}
  // Advances from t to t + h with inputs held constant.
  virtual void step(double currentTime, double stepSize) = 0;
  // Extra state beyond the bound variables (integrator state, history), appended to saved state.
  virtual std::vector<double> saveInternalState() const { return {}; }
  virtual void restoreInternalState(const std::vector<double>& /*values*/) {}

  // Makes the current hook's call return Status::warning with this message (the work is kept), e.g.
  // a crank passing its dead centre during a step.
  void warn(std::string message) { pendingWarning_ = std::move(message); }
  // True once setReal has written this variable (so a named parameter set is only overridden by
  // values the user actually gave, even when they equal another set's value).
  bool isExplicitlySet(ValueRef ref) const { return ref < bindings_.size() && bindings_[ref].set; }

  Phase phase() const noexcept { return phase_; }
  double time() const noexcept { return time_; }
  const std::string& kind() const noexcept { return info_.kind; }

 private:
  struct Binding {
    double* storage;
    bool set = false;
  };
  ValueRef add(VariableInfo variable, double* storage);
  Status fail(Status status, std::string message) noexcept;
  template <class Body>
  Status guarded(const char* call, Body&& body) noexcept;
  Status refreshOutputs() noexcept;

  ComponentInfo info_;
  std::vector<Binding> bindings_;  // indexed by value reference
  Phase phase_ = Phase::instantiated;
  double time_ = 0.0;
  double firstStepSize_ = 0.0;
  bool outputsStale_ = true;
  std::string message_;
  std::string pendingWarning_;
};

}  // namespace mechsim::sdk
