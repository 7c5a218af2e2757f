#pragma once
// The Component contract: an FMI 3.0 Co-Simulation style unit that a master steps.
//
// Lifecycle (any other order returns Status::error and leaves the instance unchanged):
//
//   instantiated ──setReal(parameters)──▶ enterInitialization(tol, t0, tStop)
//   initialization ──setReal(parameters, inputs)──▶ exitInitialization()
//   stepping ──{ setReal(inputs), getReal(any), doStep(t, h) }*──▶ terminate()
//   terminated ──▶ (only getReal, describe and destruction)
//
// Every member is noexcept: no C++ exception crosses the plugin boundary. A call that fails returns
// error/fatal and lastMessage() says what and where (naming the variable, leg or chain).
#include <cstddef>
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
};

class Component {
 public:
  virtual ~Component() = default;

  virtual const ComponentInfo& info() const noexcept = 0;

  // Parameters before enterInitialization (fixed and tunable) or during initialization; tunable
  // parameters and inputs also while stepping. NaN/Inf is refused with Status::error.
  virtual Status setReal(const ValueRef* refs, std::size_t count, const double* values) noexcept = 0;
  virtual Status getReal(const ValueRef* refs, std::size_t count, double* values) noexcept = 0;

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
