#include "mechsim/sdk/component_base.hpp"

#include "mechsim/value.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace mechsim::sdk {

namespace {

// A bound value in the saved state: Strings in texts, the rest in values (an Int64 as its bit
// pattern, so that every value round-trips).
void save(const std::variant<double*, std::int64_t*, bool*, std::string*>& storage, ComponentState& state) {
  std::visit(
      [&](auto* member) {
        using T = std::remove_pointer_t<decltype(member)>;
        if constexpr (std::is_same_v<T, std::string>) {
          state.texts.push_back(*member);
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          double bits = 0.0;
          std::memcpy(&bits, member, sizeof bits);
          state.values.push_back(bits);
        } else {
          state.values.push_back(static_cast<double>(*member));
        }
      },
      storage);
}

void restore(const std::variant<double*, std::int64_t*, bool*, std::string*>& storage, const ComponentState& state,
             std::size_t& number, std::size_t& text) {
  std::visit(
      [&](auto* member) {
        using T = std::remove_pointer_t<decltype(member)>;
        if constexpr (std::is_same_v<T, std::string>) {
          *member = state.texts[text++];
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          std::memcpy(member, &state.values[number++], sizeof *member);
        } else if constexpr (std::is_same_v<T, bool>) {
          *member = state.values[number++] != 0.0;
        } else {
          *member = state.values[number++];
        }
      },
      storage);
}

const char* phaseName(int phase) {
  static const char* names[] = {"instantiated", "initialization", "stepping", "terminated", "failed"};
  return names[phase];
}

}  // namespace

ComponentBase::ComponentBase(std::string kind, std::string description) {
  info_.kind = std::move(kind);
  info_.description = std::move(description);
}

ValueRef ComponentBase::add(VariableInfo variable, Storage storage) {
  variable.valueRef = static_cast<ValueRef>(bindings_.size());
  std::visit([&](auto* member) { variable.start = Value(*member); }, storage);
  bindings_.push_back({storage, false});
  info_.variables.push_back(std::move(variable));
  return info_.variables.back().valueRef;
}

ValueRef ComponentBase::asEnumeration(ValueRef ref, std::vector<EnumerationItem> items) {
  VariableInfo& v = info_.variables.at(ref);
  if (v.type != VariableType::int64)
    throw std::invalid_argument("asEnumeration: '" + v.name + "' is " + toString(v.type) + ", not Int64");
  v.type = VariableType::enumeration;
  v.items = std::move(items);
  if (findItem(v, std::get<std::int64_t>(v.start)) == nullptr)
    throw std::invalid_argument("asEnumeration: the start value of '" + v.name + "' is none of its items");
  return ref;
}

VariableInfo ComponentBase::variable(const std::string& name, Causality causality, Variability variability,
                                     const std::string& unit, const std::string& description, VariableType type) {
  VariableInfo v;
  v.name = name;
  v.causality = causality;
  v.variability = variability;
  v.initial = causality == Causality::output || causality == Causality::local ? Initial::calculated : Initial::exact;
  v.unit = unit;
  v.description = description;
  v.type = type;
  return v;
}

std::vector<EnumerationItem> ComponentBase::itemsNamed(const std::vector<std::string>& names) {
  std::vector<EnumerationItem> items;
  for (const auto& name : names) items.push_back({name, static_cast<std::int64_t>(items.size()), ""});
  return items;
}

ValueRef ComponentBase::addParameter(const std::string& name, double* storage, const std::string& unit,
                                     const std::string& description, Variability variability) {
  return add(variable(name, Causality::parameter, variability, unit, description, VariableType::float64), storage);
}

ValueRef ComponentBase::addInput(const std::string& name, double* storage, const std::string& unit,
                                 const std::string& description) {
  return add(variable(name, Causality::input, Variability::continuous, unit, description, VariableType::float64),
             storage);
}

ValueRef ComponentBase::addOutput(const std::string& name, double* storage, const std::string& unit,
                                  const std::string& description, const Feedthrough& feedthrough) {
  VariableInfo v = variable(name, Causality::output, Variability::continuous, unit, description, VariableType::float64);
  v.dependsOn = feedthrough.inputs();
  return add(std::move(v), storage);
}

ValueRef ComponentBase::addLocal(const std::string& name, double* storage, const std::string& unit,
                                 const std::string& description) {
  return add(variable(name, Causality::local, Variability::continuous, unit, description, VariableType::float64),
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

Status ComponentBase::admitSet(const char* call, const ValueRef* refs, std::size_t count, const void* values,
                               std::size_t storageIndex) noexcept {
  if (phase_ == Phase::terminated || phase_ == Phase::failed)
    return fail(Status::error, std::string(call) + " called in phase '" + phaseName(static_cast<int>(phase_)) + "'");
  if (count > 0 && (refs == nullptr || values == nullptr)) return fail(Status::error, std::string(call) + ": null array");
  for (std::size_t i = 0; i < count; ++i) {
    if (refs[i] >= bindings_.size())
      return fail(Status::error, std::string(call) + ": unknown value reference " + std::to_string(refs[i]));
    const VariableInfo& v = info_.variables[refs[i]];
    if (bindings_[refs[i]].storage.index() != storageIndex)
      return fail(Status::error, std::string(call) + ": '" + v.name + "' is " + toString(v.type));
    if (v.causality == Causality::output || v.causality == Causality::local)
      return fail(Status::error, std::string(call) + ": '" + v.name + "' is an " + toString(v.causality) +
                                     " and cannot be set");
    if (v.causality == Causality::parameter && phase_ == Phase::stepping && v.variability != Variability::tunable)
      return fail(Status::error, std::string(call) + ": parameter '" + v.name + "' is fixed after initialization");
  }
  return Status::ok;
}

// Checks every element before writing any, so a refused call changes nothing. `check` returns an
// empty string for a value it accepts, else why not.
template <class T, class In, class Check>
Status ComponentBase::set(const char* call, const ValueRef* refs, std::size_t count, const In* values,
                          Check&& check) noexcept {
  constexpr std::size_t index = Storage(static_cast<T*>(nullptr)).index();
  if (Status s = admitSet(call, refs, count, values, index); s != Status::ok) return s;
  try {
    for (std::size_t i = 0; i < count; ++i)
      if (const std::string why = check(info_.variables[refs[i]], values[i]); !why.empty())
        return fail(Status::error, std::string(call) + ": " + why);
    for (std::size_t i = 0; i < count; ++i) {
      *std::get<T*>(bindings_[refs[i]].storage) = values[i];
      bindings_[refs[i]].set = true;
    }
  } catch (const std::exception& e) {  // a string that cannot be copied
    return fail(Status::error, std::string(call) + ": " + e.what());
  }
  outputsStale_ = true;
  message_.clear();
  return Status::ok;
}

Status ComponentBase::setReal(const ValueRef* refs, std::size_t count, const double* values) noexcept {
  return set<double>("setReal", refs, count, values, [](const VariableInfo& v, double x) {
    if (std::isfinite(x)) return std::string();
    std::ostringstream os;
    os << "non-finite value " << x << " for '" << v.name << "'";
    return os.str();
  });
}

Status ComponentBase::setInt64(const ValueRef* refs, std::size_t count, const std::int64_t* values) noexcept {
  return set<std::int64_t>("setInt64", refs, count, values, [](const VariableInfo& v, std::int64_t n) {
    if (v.type != VariableType::enumeration || findItem(v, n) != nullptr) return std::string();
    return std::to_string(n) + " is no item of Enumeration '" + v.name + "' (" + itemNames(v) + ")";
  });
}

Status ComponentBase::setBoolean(const ValueRef* refs, std::size_t count, const bool* values) noexcept {
  return set<bool>("setBoolean", refs, count, values, [](const VariableInfo&, bool) { return std::string(); });
}

Status ComponentBase::setString(const ValueRef* refs, std::size_t count, const char* const* values) noexcept {
  return set<std::string>("setString", refs, count, values, [](const VariableInfo& v, const char* text) {
    return text != nullptr ? std::string() : "null string for '" + v.name + "'";
  });
}

Status ComponentBase::refreshOutputs() noexcept {
  if (!outputsStale_ || phase_ != Phase::stepping) return Status::ok;
  Status s = guarded("evaluateOutputs", [&] { evaluateOutputs(); });
  if (succeeded(s)) outputsStale_ = false;
  return s;
}

Status ComponentBase::admitGet(const char* call, const ValueRef* refs, std::size_t count, const void* values,
                               std::size_t storageIndex) noexcept {
  if (count > 0 && (refs == nullptr || values == nullptr)) return fail(Status::error, std::string(call) + ": null array");
  for (std::size_t i = 0; i < count; ++i) {
    if (refs[i] >= bindings_.size())
      return fail(Status::error, std::string(call) + ": unknown value reference " + std::to_string(refs[i]));
    if (bindings_[refs[i]].storage.index() != storageIndex)
      return fail(Status::error, std::string(call) + ": '" + info_.variables[refs[i]].name + "' is " +
                                     toString(info_.variables[refs[i]].type));
  }
  return refreshOutputs();
}

template <class T, class Out, class Convert>
Status ComponentBase::get(const char* call, const ValueRef* refs, std::size_t count, Out* values,
                          Convert&& convert) noexcept {
  constexpr std::size_t index = Storage(static_cast<T*>(nullptr)).index();
  const Status s = admitGet(call, refs, count, values, index);
  if (!succeeded(s)) return s;
  for (std::size_t i = 0; i < count; ++i) values[i] = convert(*std::get<T*>(bindings_[refs[i]].storage));
  return s;
}

Status ComponentBase::getReal(const ValueRef* refs, std::size_t count, double* values) noexcept {
  const Status s = get<double>("getReal", refs, count, values, [](double x) { return x; });
  if (s != Status::ok || undefinedExplanations_.empty()) return s;
  std::string why;
  try {
    why = explainUndefinedReads(refs, count);
  } catch (const std::exception& e) {
    return fail(Status::error, std::string("getReal: ") + e.what());
  }
  if (why.empty()) return s;
  message_ = info_.kind + ": getReal: " + why;
  return Status::warning;
}

void ComponentBase::explainUndefined(ValueRef ref, std::function<std::string()> reason) {
  if (ref >= bindings_.size() || !std::holds_alternative<double*>(bindings_[ref].storage) ||
      info_.variables[ref].causality != Causality::output)
    throw std::invalid_argument("explainUndefined: reference " + std::to_string(ref) + " is not a Float64 output");
  undefinedExplanations_.push_back({ref, std::move(reason)});
}

std::string ComponentBase::explainUndefinedReads(const ValueRef* refs, std::size_t count) {
  const auto undefined = [&](const UndefinedExplanation& e) { return std::isnan(*std::get<double*>(bindings_[e.ref].storage)); };
  for (UndefinedExplanation& e : undefinedExplanations_)
    if (!undefined(e)) e.told = false;  // defined again: the next stretch of NaN values is reported anew
  std::string why;
  for (UndefinedExplanation& e : undefinedExplanations_) {
    if (e.told || !undefined(e) || std::find(refs, refs + count, e.ref) == refs + count) continue;
    const std::string reason = e.reason();
    why += (why.empty() ? "" : "; ") + reason;
    for (UndefinedExplanation& other : undefinedExplanations_)  // outputs undefined for the same reason
      if (undefined(other) && other.reason() == reason) other.told = true;
  }
  return why;
}

Status ComponentBase::getInt64(const ValueRef* refs, std::size_t count, std::int64_t* values) noexcept {
  return get<std::int64_t>("getInt64", refs, count, values, [](std::int64_t n) { return n; });
}

Status ComponentBase::getBoolean(const ValueRef* refs, std::size_t count, bool* values) noexcept {
  return get<bool>("getBoolean", refs, count, values, [](bool b) { return b; });
}

Status ComponentBase::getString(const ValueRef* refs, std::size_t count, const char** values) noexcept {
  return get<std::string>("getString", refs, count, values, [](const std::string& text) { return text.c_str(); });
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
    state.texts.clear();
    state.values.reserve(bindings_.size() + 3);
    state.values.push_back(time_);
    state.values.push_back(firstStepSize_);
    for (const auto& b : bindings_) save(b.storage, state);
    for (double x : saveInternalState()) state.values.push_back(x);
  });
}

Status ComponentBase::restoreState(const ComponentState& state) noexcept {
  if (phase_ != Phase::stepping)
    return fail(Status::error, std::string("restoreState called in phase '") +
                                   phaseName(static_cast<int>(phase_)) + "'");
  std::size_t texts = 0;
  for (const auto& b : bindings_) texts += std::holds_alternative<std::string*>(b.storage) ? 1 : 0;
  const std::size_t head = 2 + bindings_.size() - texts;
  if (state.values.size() < head || state.texts.size() != texts)
    return fail(Status::error, "restoreState: the state is not one of this component");
  return guarded("restoreState", [&] {
    restoreInternalState(std::vector<double>(state.values.begin() + static_cast<std::ptrdiff_t>(head),
                                             state.values.end()));
    time_ = state.values[0];
    firstStepSize_ = state.values[1];
    std::size_t number = 2, text = 0;
    for (auto& b : bindings_) restore(b.storage, state, number, text);
    outputsStale_ = true;
  });
}

}  // namespace mechsim::sdk
