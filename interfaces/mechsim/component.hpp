#pragma once
// The Component contract: an FMI 3.0 Co-Simulation style unit that a master steps.
//
// Lifecycle (any other order returns Status::error and leaves the instance unchanged):
//
//   instantiated ──set(parameters)──▶ enterInitialization(tol, t0, tStop)
//   initialization ──set(parameters, inputs)──▶ exitInitialization()
//   stepping ──{ set(inputs), get(any), doStep(t, h) }*──▶ terminate()
//   terminated ──▶ (only get, describe and destruction)
//
// get/set come in one pair per FMI 3.0 type, as fmi3Get/SetFloat64, Int64, Boolean and String do:
// setReal/getReal for Float64, setInt64/getInt64 for Int64 and Enumeration (the item's value),
// setBoolean/getBoolean, setString/getString. A reference of another type is refused with
// Status::error, naming the variable and its type.
//
// Every member is noexcept: no C++ exception crosses the plugin boundary. A call that fails returns
// error/fatal and lastMessage() says what and where (naming the variable, leg or chain).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mechsim/status.hpp"
#include "mechsim/variable.hpp"

namespace mechsim {

// A port groups variables of one causality into an ordered vector (Drake-style), so a scenario can
// connect `traj.position` to `ik.pose` in one line; widths must match.
struct Port {
  std::string name;  // e.g. "pose"
  Causality causality = Causality::input;
  std::vector<ValueRef> elements;
};

struct ComponentInfo {
  std::string kind;         // e.g. "rus6.plant"
  std::string description;  // one line
  std::vector<VariableInfo> variables;
  std::vector<Port> ports;
  // True if doStep accepts any h > 0; false if h must stay equal to the first step taken.
  bool canHandleVariableStepSize = true;
  bool canGetAndSetState = true;
};

// Opaque saved state: whatever the component needs to resume bit-identically.
struct ComponentState {
  std::vector<double> values;
  std::vector<std::string> texts;  // String values, if the component has any
};

class Component {
 public:
  virtual ~Component() = default;

  virtual const ComponentInfo& info() const noexcept = 0;

  // Parameters before enterInitialization (fixed and tunable) or during initialization; tunable
  // parameters and inputs also while stepping. NaN/Inf is refused with Status::error.
  virtual Status setReal(const ValueRef* refs, std::size_t count, const double* values) noexcept = 0;
  virtual Status getReal(const ValueRef* refs, std::size_t count, double* values) noexcept = 0;
  // Int64 and Enumeration variables; an Enumeration refuses a value that is none of its items.
  virtual Status setInt64(const ValueRef* refs, std::size_t count, const std::int64_t* values) noexcept = 0;
  virtual Status getInt64(const ValueRef* refs, std::size_t count, std::int64_t* values) noexcept = 0;
  virtual Status setBoolean(const ValueRef* refs, std::size_t count, const bool* values) noexcept = 0;
  virtual Status getBoolean(const ValueRef* refs, std::size_t count, bool* values) noexcept = 0;
  // The component copies the strings. getString's pointers stay valid until the next call on the
  // instance (as FMI says); a caller that keeps a value copies it.
  virtual Status setString(const ValueRef* refs, std::size_t count, const char* const* values) noexcept = 0;
  virtual Status getString(const ValueRef* refs, std::size_t count, const char** values) noexcept = 0;

  virtual Status enterInitialization(double tolerance, double startTime, double stopTime) noexcept = 0;
  virtual Status exitInitialization() noexcept = 0;
  // Advance from t (the current time) to t + h with inputs held constant.
  virtual Status doStep(double currentTime, double stepSize) noexcept = 0;
  virtual Status terminate() noexcept = 0;

  virtual Status saveState(ComponentState& state) noexcept = 0;
  virtual Status restoreState(const ComponentState& state) noexcept = 0;

  // The message of the last call that did not return ok; empty otherwise.
  virtual const std::string& lastMessage() const noexcept = 0;
};

}  // namespace mechsim
