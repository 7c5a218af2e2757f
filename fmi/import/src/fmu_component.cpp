#include "fmu_component.hpp"

#include "mechsim/value.hpp"

#include <cmath>
#include <cstring>

namespace mechsim::fmi {

FmuComponent::FmuComponent(Context context, FmuDescription description, TemporaryFolder folder, SharedObject binary)
    : context_(std::move(context)), description_(std::move(description)), folder_(std::move(folder)),
      binary_(std::move(binary)) {}

void FmuComponent::logged(int status, const char* category, const char* message) noexcept {
  try {
    const std::string text = message ? message : "";
    const std::string cat = category ? category : "";
    const Status s = status >= 0 && status <= 4 ? static_cast<Status>(status) : Status::error;
    if (context_.log) context_.log({context_.instanceName, s, cat, text});
    if (s != Status::ok) pending_ += (pending_.empty() ? "" : "; ") + text;
  } catch (...) {  // out of memory: the message is lost, the FMU must not see an exception
  }
}

const char* FmuComponent::phaseName(unsigned phase) noexcept {
  switch (phase) {
    case instantiated: return "instantiated";
    case initialization: return "initialization mode";
    case stepping: return "step mode";
    case stepFailed: return "step failed (a discarded doStep)";
    case error: return "error (after a call returned error)";
    case fatal: return "fatal (after a call returned fatal)";
    case terminated: return "terminated";
  }
  return "?";
}

void FmuComponent::outOfOrder(const char* call) noexcept {
  try {
    message_ = std::string(call) + " is not allowed in phase " + phaseName(phase_) + " of FMU instance '" +
               context_.instanceName + "' (the FMI state machine forbids the corresponding call)";
  } catch (...) {
  }
}

Status FmuComponent::refuse(const std::string& message) noexcept {
  try {
    message_ = message;
  } catch (...) {
  }
  return Status::error;
}

Status FmuComponent::outcome(const char* function, int fmiStatus) noexcept {
  if (fmiStatus == 0) {  // ok after warnings logged outside a call (e.g. while instantiating): in the log only
    pending_.clear();
    message_.clear();
    return Status::ok;
  }
  Status s = Status::error;
  std::string what;
  if (fmiStatus >= 0 && fmiStatus <= 4) s = static_cast<Status>(fmiStatus);
  else if (fmiStatus == 5) what = " (fmi2Pending: asynchronous doStep, which the host does not use)";
  else what = " (not an FMI status: " + std::to_string(fmiStatus) + ")";
  if (s == Status::error) phase_ = error;
  if (s == Status::fatal) phase_ = fatal;
  try {
    message_ = std::string(function) + " returned " + toString(s) + what;
    message_ += pending_.empty() ? " (the FMU logged no message)" : ": " + pending_;
  } catch (...) {
  }
  pending_.clear();
  return s;
}

bool FmuComponent::finite(const ValueRef* refs, std::size_t count, const double* values) noexcept {
  if (!context_.guardCalls) return true;
  for (std::size_t k = 0; k < count; ++k) {
    if (std::isfinite(values[k])) continue;
    try {
      std::string name = "#" + std::to_string(refs[k]);
      for (const auto& v : description_.info.variables)
        if (v.valueRef == refs[k]) name = "'" + v.name + "'";
      refuse("setReal: " + name + " = " + (std::isnan(values[k]) ? "NaN" : values[k] < 0 ? "-Inf" : "Inf") +
             " refused: not finite");
    } catch (...) {
    }
    return false;
  }
  return true;
}

bool FmuComponent::ofType(const char* call, const ValueRef* refs, std::size_t count, VariableType a,
                          VariableType b) noexcept {
  for (std::size_t k = 0; k < count; ++k) {
    const VariableInfo* v = variable(refs[k]);
    if (v != nullptr && (v->type == a || v->type == b)) continue;
    try {
      refuse(std::string(call) + ": " +
             (v == nullptr ? "#" + std::to_string(refs[k]) + " is no variable the host exchanges"
                           : "'" + v->name + "' is " + toString(v->type)));
    } catch (...) {
    }
    return false;
  }
  return true;
}

bool FmuComponent::validItems(const char* call, const ValueRef* refs, std::size_t count,
                              const std::int64_t* values) noexcept {
  for (std::size_t k = 0; k < count; ++k) {
    const VariableInfo* v = variable(refs[k]);
    if (v != nullptr && v->type == VariableType::enumeration && findItem(*v, values[k]) == nullptr) {
      try {
        refuse(std::string(call) + ": " + std::to_string(values[k]) + " is no item of Enumeration '" + v->name +
               "' (" + itemNames(*v) + ")");
      } catch (...) {
      }
      return false;
    }
  }
  return true;
}

std::string FmuComponent::instantiationFailed(const char* function) const {
  return "FMU '" + context_.fmu + "': " + function + " returned NULL for instance '" + context_.instanceName + "'" +
         (pending_.empty() ? " (the FMU logged no message)" : "; the FMU logged: " + pending_);
}

bool FmuComponent::terminatedWithoutCall() noexcept {
  if ((phase_ & (error | fatal)) == 0) return false;
  if (!message_.empty()) message_.clear();
  return true;
}

void packState(const unsigned char* bytes, std::size_t size, ComponentState& state) {
  state.values.assign(1 + (size + sizeof(double) - 1) / sizeof(double), 0.0);
  state.values[0] = static_cast<double>(size);  // exact: sizes are far below 2^53
  if (size > 0) std::memcpy(state.values.data() + 1, bytes, size);
}

bool unpackState(const ComponentState& state, std::vector<unsigned char>& bytes) {
  if (state.values.empty() || !(state.values[0] >= 0.0)) return false;
  const auto size = static_cast<std::size_t>(state.values[0]);
  if (static_cast<double>(size) != state.values[0] || state.values.size() != 1 + (size + sizeof(double) - 1) / sizeof(double))
    return false;
  bytes.resize(size);
  if (size > 0) std::memcpy(bytes.data(), state.values.data() + 1, size);
  return true;
}

}  // namespace mechsim::fmi
