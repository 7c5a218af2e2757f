#pragma once
// ComponentBase: the lifecycle state machine, variable table and exception firewall every
// component needs, so a plugin only declares its variables and writes its equations.
//
// A derived class binds each variable to a member (addParameter/addInput/addOutput/addLocal): a double
// is a Float64 (with a unit), a std::int64_t an Int64, a bool a Boolean, a std::string a String, and
// asEnumeration() turns an Int64 into an Enumeration with named items. It groups variables into ports
// and overrides the hooks below. Hooks may throw std::exception: the base
// turns it into Status::error with the message, so nothing escapes across the plugin boundary.
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "mechsim/component.hpp"
#include "mechsim/sdk/feedthrough.hpp"

namespace mechsim::sdk {

struct SolverStatistics;
template <class P>
class ModelParameters;

class ComponentBase : public Component {
 public:
  ComponentBase(std::string kind, std::string description);

  const ComponentInfo& info() const noexcept final { return info_; }
  Status setReal(const ValueRef* refs, std::size_t count, const double* values) noexcept final;
  Status getReal(const ValueRef* refs, std::size_t count, double* values) noexcept final;
  Status setInt64(const ValueRef* refs, std::size_t count, const std::int64_t* values) noexcept final;
  Status getInt64(const ValueRef* refs, std::size_t count, std::int64_t* values) noexcept final;
  Status setBoolean(const ValueRef* refs, std::size_t count, const bool* values) noexcept final;
  Status getBoolean(const ValueRef* refs, std::size_t count, bool* values) noexcept final;
  Status setString(const ValueRef* refs, std::size_t count, const char* const* values) noexcept final;
  Status getString(const ValueRef* refs, std::size_t count, const char** values) noexcept final;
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
  // feedthrough: sdk::dependsOn({...}) the inputs it follows at the same instant, or sdk::stateOnly.
  ValueRef addOutput(const std::string& name, double* storage, const std::string& unit, const std::string& description,
                     const Feedthrough& feedthrough);
  ValueRef addLocal(const std::string& name, double* storage, const std::string& unit,
                    const std::string& description);
  // The same for Int64 (std::int64_t), Boolean (bool) and String (std::string) members, which FMI
  // gives no unit.
  template <class T>
  ValueRef addParameter(const std::string& name, T* storage, const std::string& description,
                        Variability variability = Variability::fixed) {
    return add(variable(name, Causality::parameter, variability, "", description, typeOf<T>()), storage);
  }
  template <class T>
  ValueRef addInput(const std::string& name, T* storage, const std::string& description) {
    return add(variable(name, Causality::input, Variability::continuous, "", description, typeOf<T>()), storage);
  }
  template <class T>
  ValueRef addOutput(const std::string& name, T* storage, const std::string& description,
                     const Feedthrough& feedthrough) {
    VariableInfo v = variable(name, Causality::output, Variability::continuous, "", description, typeOf<T>());
    v.dependsOn = feedthrough.inputs();
    return add(std::move(v), storage);
  }
  template <class T>
  ValueRef addLocal(const std::string& name, T* storage, const std::string& description) {
    return add(variable(name, Causality::local, Variability::continuous, "", description, typeOf<T>()), storage);
  }
  // Makes the Int64 variable `ref` an Enumeration of `items`; its current value must be one of them.
  ValueRef asEnumeration(ValueRef ref, std::vector<EnumerationItem> items);
  // Items named `names` with the values 0, 1, ... (e.g. a mechanism's parameter sets).
  static std::vector<EnumerationItem> itemsNamed(const std::vector<std::string>& names);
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
  // Float64 output `ref` is NaN in states where it is undefined (a singular parametrisation's rates):
  // reading it while NaN returns Status::warning with `reason()`, once per stretch of NaN values
  // (for every output undefined for the same reason).
  // So only a user who reads it (records or connects it) is told, and an expected state of the
  // component, where nobody needs that output, is no warning.
  void explainUndefined(ValueRef ref, std::function<std::string()> reason);
  // True once setReal has written this variable (so a named parameter set is only overridden by
  // values the user actually gave, even when they equal another set's value).
  bool isExplicitlySet(ValueRef ref) const { return ref < bindings_.size() && bindings_[ref].set; }

  Phase phase() const noexcept { return phase_; }
  double time() const noexcept { return time_; }
  const std::string& kind() const noexcept { return info_.kind; }

 private:
  // Declares a mechanism's model parameters on the component and reads which ones the user set.
  template <class P>
  friend class ModelParameters;

  using Storage = std::variant<double*, std::int64_t*, bool*, std::string*>;
  struct Binding {
    Storage storage;
    bool set = false;
  };
  struct UndefinedExplanation {
    ValueRef ref;
    std::function<std::string()> reason;
    bool told = false;  // this stretch of NaN values has been reported
  };
  // The warning for the explained outputs among refs that are NaN now (empty: none newly NaN).
  std::string explainUndefinedReads(const ValueRef* refs, std::size_t count);
  template <class T>
  static constexpr VariableType typeOf() {
    static_assert(std::is_same_v<T, std::int64_t> || std::is_same_v<T, bool> || std::is_same_v<T, std::string>,
                  "a double member is a Float64 and needs a unit (use the overload with one)");
    if constexpr (std::is_same_v<T, std::int64_t>) return VariableType::int64;
    else if constexpr (std::is_same_v<T, bool>) return VariableType::boolean;
    else return VariableType::string;
  }
  static VariableInfo variable(const std::string& name, Causality causality, Variability variability,
                               const std::string& unit, const std::string& description, VariableType type);
  ValueRef add(VariableInfo variable, Storage storage);
  // The checks every set call makes before writing anything (phase, reference, causality, type).
  Status admitSet(const char* call, const ValueRef* refs, std::size_t count, const void* values,
                  std::size_t storageIndex) noexcept;
  Status admitGet(const char* call, const ValueRef* refs, std::size_t count, const void* values,
                  std::size_t storageIndex) noexcept;
  template <class T, class In, class Check>
  Status set(const char* call, const ValueRef* refs, std::size_t count, const In* values, Check&& check) noexcept;
  template <class T, class Out, class Convert>
  Status get(const char* call, const ValueRef* refs, std::size_t count, Out* values, Convert&& convert) noexcept;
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
  std::vector<UndefinedExplanation> undefinedExplanations_;
  std::string pendingWarning_;
};

}  // namespace mechsim::sdk
