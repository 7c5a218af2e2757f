#include "mechsim/sdk/component_base.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>

namespace mechsim::sdk {

namespace {

const char* phaseName(int phase) {
  static const char* names[] = {"instantiated", "initialization", "stepping", "terminated", "failed"};
  return names[phase];
}

}  // namespace

ComponentBase::ComponentBase(std::string kind, std::string description) {
  info_.kind = std::move(kind);
  info_.description = std::move(description);
}

ValueRef ComponentBase::add(VariableInfo variable, double* storage) {
  variable.valueRef = static_cast<ValueRef>(bindings_.size());
  variable.start = *storage;
  bindings_.push_back({storage, false});
  info_.variables.push_back(std::move(variable));
  return info_.variables.back().valueRef;
}

ValueRef ComponentBase::addParameter(const std::string& name, double* storage, const std::string& unit,
                                     const std::string& description, Variability variability) {
  return add({0, name, Causality::parameter, variability, Initial::exact, unit, 0.0, description, {}},
             storage);
}

ValueRef ComponentBase::addInput(const std::string& name, double* storage, const std::string& unit,
                                 const std::string& description) {
  return add({0, name, Causality::input, Variability::continuous, Initial::exact, unit, 0.0,
              description, {}},
             storage);
}

ValueRef ComponentBase::addOutput(const std::string& name, double* storage, const std::string& unit,
                                  const std::string& description, std::vector<ValueRef> dependsOn) {
  return add({0, name, Causality::output, Variability::continuous, Initial::calculated, unit, 0.0,
              description, std::move(dependsOn)},
             storage);
}

ValueRef ComponentBase::addLocal(const std::string& name, double* storage, const std::string& unit,
                                 const std::string& description) {
  return add({0, name, Causality::local, Variability::continuous, Initial::calculated, unit, 0.0,
              description, {}},
             storage);
}

void ComponentBase::addPort(const std::string& name, Causality causality, std::vector<ValueRef> elements) {
  info_.ports.push_back({name, causality, std::move(elements)});
}

std::vector<ValueRef> ComponentBase::allInputs() const {
  std::vector<ValueRef> inputs;
  for (const auto& v : info_.variables)
    if (v.causality == Causality::input) inputs.push_back(v.valueRef);
  return inputs;
}

void ComponentBase::onEnterInitialization(double, double, double) {}

Status ComponentBase::fail(Status status, std::string message) noexcept {
  message_ = info_.kind + ": " + std::move(message);
  if (status == Status::fatal) phase_ = Phase::failed;
  return status;
}

template <class Body>
Status ComponentBase::guarded(const char* call, Body&& body) noexcept {
  try {
    message_.clear();
    pendingWarning_.clear();
    body();
    if (pendingWarning_.empty()) return Status::ok;
    message_ = info_.kind + ": " + call + ": " + pendingWarning_;
    pendingWarning_.clear();
    return Status::warning;
  } catch (const std::exception& e) {
    return fail(Status::error, std::string(call) + ": " + e.what());
  } catch (...) {
    return fail(Status::fatal, std::string(call) + ": unknown exception");
  }
}

Status ComponentBase::setReal(const ValueRef* refs, std::size_t count, const double* values) noexcept {
  if (phase_ == Phase::terminated || phase_ == Phase::failed)
    return fail(Status::error, std::string("setReal called in phase '") +
                                   phaseName(static_cast<int>(phase_)) + "'");
  if (count > 0 && (refs == nullptr || values == nullptr))
    return fail(Status::error, "setReal: null array");
  // Check every element before writing any, so a refused call changes nothing.
  for (std::size_t i = 0; i < count; ++i) {
    if (refs[i] >= bindings_.size())
      return fail(Status::error, "setReal: unknown value reference " + std::to_string(refs[i]));
    const VariableInfo& v = info_.variables[refs[i]];
    if (v.causality == Causality::output || v.causality == Causality::local)
      return fail(Status::error, "setReal: '" + v.name + "' is an " + toString(v.causality) +
                                     " and cannot be set");
    if (v.causality == Causality::parameter && phase_ == Phase::stepping &&
        v.variability != Variability::tunable)
      return fail(Status::error, "setReal: parameter '" + v.name + "' is fixed after initialization");
    if (!std::isfinite(values[i])) {
      std::ostringstream os;
      os << "setReal: non-finite value " << values[i] << " for '" << v.name << "'";
      return fail(Status::error, os.str());
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    *bindings_[refs[i]].storage = values[i];
    bindings_[refs[i]].set = true;
  }
  outputsStale_ = true;
  message_.clear();
  return Status::ok;
}

Status ComponentBase::refreshOutputs() noexcept {
  if (!outputsStale_ || phase_ != Phase::stepping) return Status::ok;
  Status s = guarded("evaluateOutputs", [&] { evaluateOutputs(); });
  if (succeeded(s)) outputsStale_ = false;
  return s;
}

Status ComponentBase::getReal(const ValueRef* refs, std::size_t count, double* values) noexcept {
  if (count > 0 && (refs == nullptr || values == nullptr))
    return fail(Status::error, "getReal: null array");
  for (std::size_t i = 0; i < count; ++i)
    if (refs[i] >= bindings_.size())
      return fail(Status::error, "getReal: unknown value reference " + std::to_string(refs[i]));
  const Status s = refreshOutputs();
  if (!succeeded(s)) return s;
  for (std::size_t i = 0; i < count; ++i) values[i] = *bindings_[refs[i]].storage;
  return s;
}

Status ComponentBase::enterInitialization(double tolerance, double startTime, double stopTime) noexcept {
  if (phase_ != Phase::instantiated)
    return fail(Status::error, std::string("enterInitialization called in phase '") +
                                   phaseName(static_cast<int>(phase_)) + "'");
  if (!std::isfinite(startTime) || !std::isfinite(stopTime) || stopTime < startTime ||
      !(tolerance >= 0.0))
    return fail(Status::error, "enterInitialization: need finite startTime <= stopTime and tolerance >= 0");
  Status s = guarded("enterInitialization", [&] { onEnterInitialization(tolerance, startTime, stopTime); });
  if (!succeeded(s)) return s;
  time_ = startTime;
  phase_ = Phase::initialization;
  return Status::ok;
}

Status ComponentBase::exitInitialization() noexcept {
  if (phase_ != Phase::initialization)
    return fail(Status::error, std::string("exitInitialization called in phase '") +
                                   phaseName(static_cast<int>(phase_)) + "'");
  Status s = guarded("exitInitialization", [&] { onExitInitialization(); });
  if (!succeeded(s)) return s;
  phase_ = Phase::stepping;
  outputsStale_ = true;
  const std::string hookMessage = message_;  // a warning of the hook: the refresh clears message_
  const Status outputs = refreshOutputs();
  if (!succeeded(outputs)) return outputs;
  if (!hookMessage.empty()) message_ = message_.empty() ? hookMessage : hookMessage + "; " + message_;
  return std::max(s, outputs);
}

Status ComponentBase::doStep(double currentTime, double stepSize) noexcept {
  if (phase_ != Phase::stepping)
    return fail(Status::error, std::string("doStep called in phase '") +
                                   phaseName(static_cast<int>(phase_)) + "'");
  if (!std::isfinite(currentTime) || !std::isfinite(stepSize) || stepSize <= 0.0)
    return fail(Status::error, "doStep: need a finite time and a step size > 0");
  if (!info_.canHandleVariableStepSize) {
    if (firstStepSize_ == 0.0) firstStepSize_ = stepSize;
    if (stepSize != firstStepSize_) {
      std::ostringstream os;
      os.precision(17);
      os << "doStep: this component needs a fixed step size " << firstStepSize_ << " s, got " << stepSize;
      return fail(Status::error, os.str());
    }
  }
  if (Status s = refreshOutputs(); !succeeded(s)) return s;
  Status s = guarded("doStep", [&] { step(currentTime, stepSize); });
  if (!succeeded(s)) {
    std::ostringstream os;
    os.precision(10);
    os << " (step from t = " << currentTime << " s, h = " << stepSize << " s)";
    message_ += os.str();
    return s;
  }
  time_ = currentTime + stepSize;
  outputsStale_ = true;
  return s;
}

Status ComponentBase::terminate() noexcept {
  if (phase_ != Phase::stepping && phase_ != Phase::initialization)
    return fail(Status::error, std::string("terminate called in phase '") +
                                   phaseName(static_cast<int>(phase_)) + "'");
  phase_ = Phase::terminated;
  return Status::ok;
}

Status ComponentBase::saveState(ComponentState& state) noexcept {
  if (phase_ != Phase::stepping)
    return fail(Status::error, std::string("saveState called in phase '") +
                                   phaseName(static_cast<int>(phase_)) + "'");
  return guarded("saveState", [&] {
    state.values.clear();
    state.values.reserve(bindings_.size() + 3);
    state.values.push_back(time_);
    state.values.push_back(firstStepSize_);
    for (const auto& b : bindings_) state.values.push_back(*b.storage);
    for (double x : saveInternalState()) state.values.push_back(x);
  });
}

Status ComponentBase::restoreState(const ComponentState& state) noexcept {
  if (phase_ != Phase::stepping)
    return fail(Status::error, std::string("restoreState called in phase '") +
                                   phaseName(static_cast<int>(phase_)) + "'");
  const std::size_t head = 2 + bindings_.size();
  if (state.values.size() < head) return fail(Status::error, "restoreState: state is too short");
  return guarded("restoreState", [&] {
    restoreInternalState(std::vector<double>(state.values.begin() + static_cast<std::ptrdiff_t>(head),
                                             state.values.end()));
    time_ = state.values[0];
    firstStepSize_ = state.values[1];
    for (std::size_t i = 0; i < bindings_.size(); ++i) *bindings_[i].storage = state.values[2 + i];
    outputsStale_ = true;
  });
}

}  // namespace mechsim::sdk
