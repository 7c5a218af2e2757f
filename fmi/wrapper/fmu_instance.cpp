#include "fmu_instance.hpp"

#include <cfloat>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "mechsim/fmi/defaults.hpp"
#include "mechsim/fmi/instantiation_token.hpp"
#include "mechsim/value.hpp"

namespace mechsim::fmi {

namespace {

// An FMU state: the component's saved state and where the FMU was.
struct SavedState {
  ComponentState component;
  double time = 0.0;
};

// Serialised form: magic, time, number of values, values, number of texts, then each text's length
// and bytes (native byte order: an FMU state is only read back by the same binary on the same platform).
constexpr char kMagic[8] = {'m', 's', 'f', 'm', 'u', 's', 't', '2'};

const char* categoryOf(Status s) {
  switch (s) {
    case Status::ok: return "logAll";
    case Status::warning: return "logStatusWarning";
    case Status::discard: return "logStatusDiscard";
    case Status::error: return "logStatusError";
    case Status::fatal: return "logStatusFatal";
  }
  return "logAll";
}

std::string readFile(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + file + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::unique_ptr<FmuInstance> FmuInstance::instantiate(const Setup& setup) noexcept {
  auto fail = [&](const std::string& why) -> std::unique_ptr<FmuInstance> {
    if (setup.log) setup.log(Status::error, "logStatusError", "instantiate '" + setup.instanceName + "': " + why);
    return nullptr;
  };
  try {
    const std::string folder = setup.resourceFolder + kManifestFolder + "/";
    FmuManifest manifest = parseManifest(readFile(folder + kManifestFile));
    auto library = std::make_unique<PluginLibrary>(folder, manifest);
    std::unique_ptr<FmuInstance> instance(new FmuInstance(setup, std::move(library), std::move(manifest)));
    instance->createComponent();
    const PluginDescriptor& d = instance->library_->descriptor();
    const std::string expected = instantiationToken(setup.fmiVersion, instance->component_->info(), d.name, d.version,
                                                    instance->manifest_.parameters);
    if (setup.instantiationToken != expected)
      return fail("instantiation token '" + setup.instantiationToken + "' does not match this FMU's '" + expected +
                  "' (is the modelDescription.xml from another export?)");
    return instance;
  } catch (const std::exception& e) {
    return fail(e.what());
  } catch (...) {
    return fail("unknown exception");
  }
}

FmuInstance::FmuInstance(const Setup& setup, std::unique_ptr<PluginLibrary> library, FmuManifest manifest)
    : setup_(setup), library_(std::move(library)), manifest_(std::move(manifest)), loggingOn_(setup.loggingOn) {}

void FmuInstance::createComponent() {
  component_ = library_->create();
  timeRef_ = static_cast<ValueRef>(component_->info().variables.size());
  for (const auto& p : manifest_.parameters) {
    const VariableInfo* v = nullptr;
    for (const auto& candidate : component_->info().variables)
      if (candidate.valueRef == p.valueRef) v = &candidate;
    if (v == nullptr || !succeeded(setValue(*component_, *v, p.value)))
      throw std::runtime_error("export-time parameter #" + std::to_string(p.valueRef) +
                               " refused: " + (v == nullptr ? "no such variable" : component_->lastMessage()));
  }
  state_ = FmuState::instantiated;
  time_ = 0.0;
  lastStep_ = Status::ok;
  experiment_ = {};
}

void FmuInstance::log(Status status, const std::string& message) const {
  if (!setup_.log) return;
  const char* category = categoryOf(status);
  // Errors always reach the importer; the rest only with debug logging on and the category enabled.
  const bool always = status == Status::error || status == Status::fatal;
  if (!always && (!loggingOn_ || (!categories_.empty() && categories_.count(category) == 0))) return;
  setup_.log(status, category, message);
}

Status FmuInstance::refuse(const char* function, const std::string& why) {
  log(Status::error, std::string(function) + ": " + why);
  return Status::error;
}

std::string FmuInstance::variableText(ValueRef ref) const {
  const std::string reference = "value reference " + std::to_string(ref);
  for (const auto& v : component_->info().variables)
    if (v.valueRef == ref) return std::string(toString(v.type)) + " '" + v.name + "' (" + reference + ")";
  return reference;
}

Status FmuInstance::unsupported(const char* function, const std::string& why) {
  return refuse(function, "not supported by this FMU: " + why);
}

bool FmuInstance::admit(Call call, const char* function) {
  if (allowed(call, state_)) return true;
  refuse(function, std::string("not allowed in state '") + toString(state_) + "'");
  return false;
}

Status FmuInstance::outcome(const char* function, Status status) {
  if (status == Status::ok) return status;
  log(status, std::string(function) + ": " + component_->lastMessage());
  if (status == Status::error) state_ = FmuState::error;
  if (status == Status::fatal) state_ = FmuState::fatal;
  return status;
}

Status FmuInstance::setDebugLogging(const char* function, bool loggingOn, std::size_t n, const char* const categories[]) {
  if (!admit(Call::setDebugLogging, function)) return Status::error;
  if (n > 0 && categories == nullptr) return refuse(function, "nCategories > 0 but categories is null");
  std::set<std::string> enabled;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string c = categories[i] ? categories[i] : "";
    bool known = false;
    for (const char* k : kLogCategories) known = known || c == k;
    if (!known) return refuse(function, "unknown log category '" + c + "'");
    enabled.insert(c);
  }
  loggingOn_ = loggingOn;
  categories_ = std::move(enabled);
  return Status::ok;
}

Status FmuInstance::setupExperiment(const char* function, bool toleranceDefined, double tolerance, double startTime,
                                    bool stopTimeDefined, double stopTime) {
  if (!admit(Call::setupExperiment, function)) return Status::error;
  experiment_ = {toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime};
  return Status::ok;
}

Status FmuInstance::enterInitialization(const char* function, bool toleranceDefined, double tolerance, double startTime,
                                        bool stopTimeDefined, double stopTime) {
  if (!admit(Call::enterInitialization, function)) return Status::error;
  if (!std::isfinite(startTime)) return refuse(function, "startTime is not finite");
  // Without a stop time the component runs open-ended; it needs a finite one.
  const Status s = component_->enterInitialization(toleranceDefined ? tolerance : kDefaultTolerance, startTime,
                                                   stopTimeDefined ? stopTime : DBL_MAX);
  if (succeeded(s)) {
    state_ = FmuState::initialization;
    time_ = startTime;
  }
  return outcome(function, s);
}

Status FmuInstance::enterInitializationWithStoredExperiment(const char* function) {
  const Experiment e = experiment_;
  return enterInitialization(function, e.toleranceDefined, e.tolerance, e.startTime, e.stopTimeDefined, e.stopTime);
}

Status FmuInstance::exitInitialization(const char* function) {
  if (!admit(Call::exitInitialization, function)) return Status::error;
  const Status s = component_->exitInitialization();
  if (succeeded(s)) state_ = FmuState::stepping;
  return outcome(function, s);
}

Status FmuInstance::doStep(const char* function, double currentTime, double stepSize, double* lastSuccessfulTime) {
  if (lastSuccessfulTime) *lastSuccessfulTime = time_;
  if (!admit(Call::doStep, function)) return Status::error;
  const Status s = component_->doStep(currentTime, stepSize);
  lastStep_ = s;
  if (succeeded(s)) {
    time_ = currentTime + stepSize;
    if (lastSuccessfulTime) *lastSuccessfulTime = time_;
  }
  // Discard: FMI 3.0 stays in Step Mode, FMI 2.0 goes to stepFailed; either way the importer can
  // restore an FMU state and retry.
  if (s == Status::discard && setup_.fmiVersion == 2) state_ = FmuState::stepFailed;
  return outcome(function, s);
}

Status FmuInstance::terminate(const char* function) {
  if (!admit(Call::terminate, function)) return Status::error;
  // The component knows no stepFailed: from there, FMI 2.0 termination only ends the run.
  const Status s = state_ == FmuState::stepFailed ? Status::ok : component_->terminate();
  if (succeeded(s)) state_ = FmuState::terminated;
  return outcome(function, s);
}

Status FmuInstance::reset(const char* function) {
  if (!admit(Call::reset, function)) return Status::error;
  try {
    createComponent();
  } catch (const std::exception& e) {
    state_ = FmuState::fatal;
    log(Status::fatal, std::string(function) + ": " + e.what());
    return Status::fatal;
  }
  return Status::ok;
}

Status FmuInstance::getFloat64(const char* function, const ValueRef* refs, std::size_t nRefs, double* values,
                               std::size_t nValues) {
  if (!admit(Call::getValues, function)) return Status::error;
  if (nRefs != nValues) return refuse(function, "nValues must equal nValueReferences (scalar variables only)");
  if (nRefs > 0 && (refs == nullptr || values == nullptr)) return refuse(function, "null array");
  bool hasTime = false;
  for (std::size_t i = 0; i < nRefs; ++i) hasTime = hasTime || refs[i] == timeRef_;
  if (!hasTime) return outcome(function, component_->getReal(refs, nRefs, values));
  for (std::size_t i = 0; i < nRefs; ++i) {
    if (refs[i] == timeRef_) {
      values[i] = time_;
      continue;
    }
    const Status s = component_->getReal(&refs[i], 1, &values[i]);
    if (s != Status::ok) return outcome(function, s);
  }
  return Status::ok;
}

Status FmuInstance::setFloat64(const char* function, const ValueRef* refs, std::size_t nRefs, const double* values,
                               std::size_t nValues) {
  if (!admit(Call::setValues, function)) return Status::error;
  if (nRefs != nValues) return refuse(function, "nValues must equal nValueReferences (scalar variables only)");
  if (nRefs > 0 && (refs == nullptr || values == nullptr)) return refuse(function, "null array");
  for (std::size_t i = 0; i < nRefs; ++i)
    if (refs[i] == timeRef_) return refuse(function, "'time' is the independent variable and cannot be set");
  return outcome(function, component_->setReal(refs, nRefs, values));
}

template <class Values, class Body>
Status FmuInstance::access(const char* function, Call call, const ValueRef* refs, std::size_t nRefs, Values values,
                           std::size_t nValues, Body&& body) {
  if (!admit(call, function)) return Status::error;
  if (nRefs != nValues) return refuse(function, "nValues must equal nValueReferences (scalar variables only)");
  if (nRefs > 0 && (refs == nullptr || values == nullptr)) return refuse(function, "null array");
  for (std::size_t i = 0; i < nRefs; ++i)
    if (refs[i] == timeRef_) return refuse(function, "'time' is a Float64 variable");
  return outcome(function, body());
}

Status FmuInstance::getInt64(const char* function, const ValueRef* refs, std::size_t nRefs, std::int64_t* values,
                             std::size_t nValues) {
  return access(function, Call::getValues, refs, nRefs, values, nValues,
                [&] { return component_->getInt64(refs, nRefs, values); });
}

Status FmuInstance::setInt64(const char* function, const ValueRef* refs, std::size_t nRefs, const std::int64_t* values,
                             std::size_t nValues) {
  return access(function, Call::setValues, refs, nRefs, values, nValues,
                [&] { return component_->setInt64(refs, nRefs, values); });
}

Status FmuInstance::getBoolean(const char* function, const ValueRef* refs, std::size_t nRefs, bool* values,
                               std::size_t nValues) {
  return access(function, Call::getValues, refs, nRefs, values, nValues,
                [&] { return component_->getBoolean(refs, nRefs, values); });
}

Status FmuInstance::setBoolean(const char* function, const ValueRef* refs, std::size_t nRefs, const bool* values,
                               std::size_t nValues) {
  return access(function, Call::setValues, refs, nRefs, values, nValues,
                [&] { return component_->setBoolean(refs, nRefs, values); });
}

Status FmuInstance::getString(const char* function, const ValueRef* refs, std::size_t nRefs, const char** values,
                              std::size_t nValues) {
  return access(function, Call::getValues, refs, nRefs, values, nValues,
                [&] { return component_->getString(refs, nRefs, values); });
}

Status FmuInstance::setString(const char* function, const ValueRef* refs, std::size_t nRefs, const char* const* values,
                              std::size_t nValues) {
  return access(function, Call::setValues, refs, nRefs, values, nValues,
                [&] { return component_->setString(refs, nRefs, values); });
}

Status FmuInstance::accessMissingType(const char* function, Call call, const char* type, const ValueRef* refs,
                                      std::size_t nRefs) {
  if (!admit(call, function)) return Status::error;
  if (nRefs == 0) return Status::ok;
  if (refs == nullptr) return refuse(function, "null array");
  return refuse(function, "value reference " + std::to_string(refs[0]) + " is not a " + type +
                              " variable (this FMU has Float64, Int64, Boolean, String and Enumeration variables)");
}

Status FmuInstance::getFmuState(const char* function, void** fmuState) {
  if (!admit(Call::getFmuState, function)) return Status::error;
  if (fmuState == nullptr) return refuse(function, "FMUState pointer is null");
  // A non-null *fmuState is a state of this instance to overwrite (FMI 3.0 §2.2.6.4).
  auto* saved = static_cast<SavedState*>(*fmuState);
  std::unique_ptr<SavedState> fresh;
  if (saved == nullptr) {
    fresh = std::make_unique<SavedState>();
    saved = fresh.get();
  }
  const Status s = component_->saveState(saved->component);
  if (!succeeded(s)) return outcome(function, s);
  saved->time = time_;
  if (fresh) *fmuState = fresh.release();
  return outcome(function, s);
}

Status FmuInstance::setFmuState(const char* function, const void* fmuState) {
  if (!admit(Call::setFmuState, function)) return Status::error;
  if (fmuState == nullptr) return refuse(function, "FMUState is null");
  const auto* saved = static_cast<const SavedState*>(fmuState);
  const Status s = component_->restoreState(saved->component);
  if (succeeded(s)) {
    time_ = saved->time;
    state_ = FmuState::stepping;  // the state was taken in Step Mode
    lastStep_ = Status::ok;
  }
  return outcome(function, s);
}

Status FmuInstance::freeFmuState(const char* function, void** fmuState) {
  if (!admit(Call::freeFmuState, function)) return Status::error;
  if (fmuState == nullptr) return Status::ok;
  delete static_cast<SavedState*>(*fmuState);
  *fmuState = nullptr;
  return Status::ok;
}

Status FmuInstance::serializedSize(const char* function, const void* fmuState, std::size_t* size) {
  if (!admit(Call::freeFmuState, function)) return Status::error;
  if (fmuState == nullptr || size == nullptr) return refuse(function, "null FMUState or size");
  const auto* saved = static_cast<const SavedState*>(fmuState);
  *size = sizeof kMagic + sizeof(double) + 2 * sizeof(std::uint64_t) + saved->component.values.size() * sizeof(double);
  for (const auto& text : saved->component.texts) *size += sizeof(std::uint64_t) + text.size();
  return Status::ok;
}

Status FmuInstance::serialize(const char* function, const void* fmuState, unsigned char* bytes, std::size_t size) {
  std::size_t needed = 0;
  if (Status s = serializedSize(function, fmuState, &needed); s != Status::ok) return s;
  if (bytes == nullptr || size < needed)
    return refuse(function, "buffer of " + std::to_string(size) + " bytes, the state needs " + std::to_string(needed));
  const auto* saved = static_cast<const SavedState*>(fmuState);
  const std::uint64_t count = saved->component.values.size();
  unsigned char* p = bytes;
  std::memcpy(p, kMagic, sizeof kMagic);
  p += sizeof kMagic;
  std::memcpy(p, &saved->time, sizeof(double));
  p += sizeof(double);
  std::memcpy(p, &count, sizeof count);
  p += sizeof count;
  if (count > 0) std::memcpy(p, saved->component.values.data(), count * sizeof(double));
  p += count * sizeof(double);
  const std::uint64_t texts = saved->component.texts.size();
  std::memcpy(p, &texts, sizeof texts);
  p += sizeof texts;
  for (const auto& text : saved->component.texts) {
    const std::uint64_t length = text.size();
    std::memcpy(p, &length, sizeof length);
    p += sizeof length;
    std::memcpy(p, text.data(), text.size());
    p += text.size();
  }
  return Status::ok;
}

Status FmuInstance::deserialize(const char* function, const unsigned char* bytes, std::size_t size, void** fmuState) {
  if (!admit(Call::freeFmuState, function)) return Status::error;
  if (bytes == nullptr || fmuState == nullptr) return refuse(function, "null array or FMUState pointer");
  const std::size_t head = sizeof kMagic + sizeof(double) + sizeof(std::uint64_t);
  if (size < head || std::memcmp(bytes, kMagic, sizeof kMagic) != 0)
    return refuse(function, "not a serialized state of a mechsim FMU");
  auto saved = std::make_unique<SavedState>();
  std::uint64_t count = 0;
  std::memcpy(&saved->time, bytes + sizeof kMagic, sizeof(double));
  std::memcpy(&count, bytes + sizeof kMagic + sizeof(double), sizeof count);
  const auto broken = [&] {
    return refuse(function, "serialized state of " + std::to_string(size) + " bytes does not hold " +
                                std::to_string(count) + " values and their texts");
  };
  if (count > (size - head) / sizeof(double) || size - head - count * sizeof(double) < sizeof(std::uint64_t))
    return broken();
  saved->component.values.resize(count);
  if (count > 0) std::memcpy(saved->component.values.data(), bytes + head, count * sizeof(double));
  std::size_t at = head + count * sizeof(double);
  std::uint64_t texts = 0;
  std::memcpy(&texts, bytes + at, sizeof texts);
  at += sizeof texts;
  for (std::uint64_t k = 0; k < texts; ++k) {
    std::uint64_t length = 0;
    if (size - at < sizeof length) return broken();
    std::memcpy(&length, bytes + at, sizeof length);
    at += sizeof length;
    if (size - at < length) return broken();
    saved->component.texts.emplace_back(reinterpret_cast<const char*>(bytes + at), length);
    at += length;
  }
  if (at != size) return broken();
  *fmuState = saved.release();
  return Status::ok;
}

Status FmuInstance::lastStepStatus(const char* function, Status* status) {
  if (!admit(Call::getStatus, function)) return Status::error;
  if (status == nullptr) return refuse(function, "value is null");
  *status = lastStep_;
  return Status::ok;
}

Status FmuInstance::lastSuccessfulTime(const char* function, double* time) {
  if (!admit(Call::getStatus, function)) return Status::error;
  if (time == nullptr) return refuse(function, "value is null");
  *time = time_;
  return Status::ok;
}

Status FmuInstance::terminatedStatus(const char* function, bool* terminated) {
  if (!admit(Call::getStatus, function)) return Status::error;
  if (terminated == nullptr) return refuse(function, "value is null");
  *terminated = false;  // the component never asks to end the simulation
  return Status::ok;
}

}  // namespace mechsim::fmi
