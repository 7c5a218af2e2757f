// An FMI 2.0 Co-Simulation FMU as a Component (fmu_component.hpp has the phases).
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include "fmu_components.hpp"
#include "mechsim/fmi/fmi2.h"

namespace mechsim::fmi {

namespace {

// FMI 2.0 messages are printf formats.
void logger(fmi2ComponentEnvironment environment, fmi2String, fmi2Status status, fmi2String category,
            fmi2String message, ...) {
  char text[4096] = "";
  if (message != nullptr) {
    std::va_list args;
    va_start(args, message);
    std::vsnprintf(text, sizeof text, message, args);
    va_end(args);
  }
  static_cast<FmuComponent*>(environment)->logged(status, category, text);
}

// fmuResourceLocation: a file URI (RFC 3986: every byte outside the unreserved set and '/' escaped).
std::string fileUri(const std::string& path) {
  std::string uri = "file://";
  for (unsigned char c : path) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '.' || c == '_' || c == '~') {
      uri += static_cast<char>(c);
    } else {
      char escaped[4];
      std::snprintf(escaped, sizeof escaped, "%%%02X", c);
      uri += escaped;
    }
  }
  return uri;
}

class Fmu2Component final : public FmuComponent {
 public:
  Fmu2Component(Context context, FmuDescription description, TemporaryFolder unzipped, SharedObject library)
      : FmuComponent(std::move(context), std::move(description), std::move(unzipped), std::move(library)) {
    const SharedObject& b = this->binary();
    const std::string fmu = "FMU '" + this->context().fmu + "': ";
    const char* version = b.function<fmi2GetVersionFunction>("fmi2GetVersion")();
    if (version == nullptr || std::string(version) != "2.0")
      throw FmuError(fmu + "fmi2GetVersion returned '" + (version ? version : "NULL") +
                     "', but modelDescription.xml says fmiVersion 2.0");
    const char* platform = b.function<fmi2GetTypesPlatformFunction>("fmi2GetTypesPlatform")();
    if (platform == nullptr || std::string(platform) != "default")
      throw FmuError(fmu + "fmi2GetTypesPlatform returned '" + (platform ? platform : "NULL") +
                     "'; this host uses the standard's \"default\" types");
    auto* instantiate = b.function<fmi2InstantiateFunction>("fmi2Instantiate");
    free_ = b.function<fmi2FreeInstanceFunction>("fmi2FreeInstance");
    setup_ = b.function<fmi2SetupExperimentFunction>("fmi2SetupExperiment");
    enterInitialization_ = b.function<fmi2ComponentFunction>("fmi2EnterInitializationMode");
    exitInitialization_ = b.function<fmi2ComponentFunction>("fmi2ExitInitializationMode");
    terminate_ = b.function<fmi2ComponentFunction>("fmi2Terminate");
    get_ = b.function<fmi2GetRealFunction>("fmi2GetReal");
    set_ = b.function<fmi2SetRealFunction>("fmi2SetReal");
    // The functions of the other types only where variables need them (a get-only FMU need not set).
    using T = VariableType;
    if (has(T::int64, T::enumeration, false)) getInteger_ = b.function<fmi2GetIntegerFunction>("fmi2GetInteger");
    if (has(T::int64, T::enumeration, true)) setInteger_ = b.function<fmi2SetIntegerFunction>("fmi2SetInteger");
    if (has(T::boolean, T::boolean, false)) getBoolean_ = b.function<fmi2GetBooleanFunction>("fmi2GetBoolean");
    if (has(T::boolean, T::boolean, true)) setBoolean_ = b.function<fmi2SetBooleanFunction>("fmi2SetBoolean");
    if (has(T::string, T::string, false)) getString_ = b.function<fmi2GetStringFunction>("fmi2GetString");
    if (has(T::string, T::string, true)) setString_ = b.function<fmi2SetStringFunction>("fmi2SetString");
    doStep_ = b.function<fmi2DoStepFunction>("fmi2DoStep");
    booleanStatus_ = b.function<fmi2GetBooleanStatusFunction>("fmi2GetBooleanStatus");
    if (info().canGetAndSetState) {
      getState_ = b.function<fmi2GetFMUstateFunction>("fmi2GetFMUstate");
      setState_ = b.function<fmi2SetFMUstateFunction>("fmi2SetFMUstate");
      freeState_ = b.function<fmi2FreeFMUstateFunction>("fmi2FreeFMUstate");
      stateSize_ = b.function<fmi2SerializedFMUstateSizeFunction>("fmi2SerializedFMUstateSize");
      serialize_ = b.function<fmi2SerializeFMUstateFunction>("fmi2SerializeFMUstate");
      deserialize_ = b.function<fmi2DeSerializeFMUstateFunction>("fmi2DeSerializeFMUstate");
    }
    callbacks_ = {logger, std::calloc, std::free, nullptr, static_cast<FmuComponent*>(this)};
    const std::string resources = fileUri((folder() / "resources").string());
    instance_ = instantiate(this->context().instanceName.c_str(), fmi2CoSimulation,
                            this->description().instantiationToken.c_str(), resources.c_str(), &callbacks_,
                            fmi2False, fmi2True);
    if (instance_ == nullptr) throw FmuError(instantiationFailed("fmi2Instantiate"));
  }

  ~Fmu2Component() override {
    if (phase_ != fatal) free_(instance_);
  }

  Status setReal(const ValueRef* refs, std::size_t count, const double* values) noexcept override {
    if (!admit("setReal", kSettable) || !finite(refs, count, values)) return Status::error;
    return finish("fmi2SetReal", set_(instance_, refs, count, values));
  }

  Status getReal(const ValueRef* refs, std::size_t count, double* values) noexcept override {
    if (!admit("getReal", kReadable)) return Status::error;
    return finish("fmi2GetReal", get_(instance_, refs, count, values));
  }

  Status enterInitialization(double tolerance, double startTime, double stopTime) noexcept override {
    if (!admit("enterInitialization", instantiated)) return Status::error;
    Status s = finish("fmi2SetupExperiment", setup_(instance_, fmi2True, tolerance, startTime, fmi2True, stopTime));
    if (succeeded(s)) s = finish("fmi2EnterInitializationMode", enterInitialization_(instance_));
    if (succeeded(s)) phase_ = initialization;
    return s;
  }

  // FMI 2.0 Integer and Enumeration values are 32-bit ints, its Booleans ints (FMI 2.0 §3.2.2).
  Status setInt64(const ValueRef* refs, std::size_t count, const std::int64_t* values) noexcept override {
    if (!admit("setInt64", kSettable) || !ofType("setInt64", refs, count, VariableType::int64, VariableType::enumeration) ||
        !validItems("setInt64", refs, count, values) || !reserve(count))
      return Status::error;
    for (std::size_t k = 0; k < count; ++k) {
      if (values[k] < std::numeric_limits<fmi2Integer>::min() || values[k] > std::numeric_limits<fmi2Integer>::max())
        return refuse("setInt64: " + std::to_string(values[k]) + " for " + toString(variable(refs[k])->type) + " '" +
                      variable(refs[k])->name + "' is beyond the 32 bits of an FMI 2.0 Integer");
      integers_[k] = static_cast<fmi2Integer>(values[k]);
    }
    if (setInteger_ == nullptr) return refuse("fmi2SetInteger: the FMU declares no variable of this type that can be set");
    return finish("fmi2SetInteger", setInteger_(instance_, refs, count, integers_.data()));
  }
  Status getInt64(const ValueRef* refs, std::size_t count, std::int64_t* values) noexcept override {
    if (!admit("getInt64", kReadable) || !ofType("getInt64", refs, count, VariableType::int64, VariableType::enumeration) ||
        !reserve(count))
      return Status::error;
    const Status s = finish("fmi2GetInteger", getInteger_(instance_, refs, count, integers_.data()));
    for (std::size_t k = 0; k < count && succeeded(s); ++k) values[k] = integers_[k];
    return s;
  }
  Status setBoolean(const ValueRef* refs, std::size_t count, const bool* values) noexcept override {
    if (!admit("setBoolean", kSettable) || !ofType("setBoolean", refs, count, VariableType::boolean, VariableType::boolean) ||
        !reserve(count))
      return Status::error;
    for (std::size_t k = 0; k < count; ++k) integers_[k] = values[k] ? fmi2True : fmi2False;
    if (setBoolean_ == nullptr) return refuse("fmi2SetBoolean: the FMU declares no variable of this type that can be set");
    return finish("fmi2SetBoolean", setBoolean_(instance_, refs, count, integers_.data()));
  }
  Status getBoolean(const ValueRef* refs, std::size_t count, bool* values) noexcept override {
    if (!admit("getBoolean", kReadable) || !ofType("getBoolean", refs, count, VariableType::boolean, VariableType::boolean) ||
        !reserve(count))
      return Status::error;
    const Status s = finish("fmi2GetBoolean", getBoolean_(instance_, refs, count, integers_.data()));
    for (std::size_t k = 0; k < count && succeeded(s); ++k) values[k] = integers_[k] != fmi2False;
    return s;
  }
  Status setString(const ValueRef* refs, std::size_t count, const char* const* values) noexcept override {
    if (!admit("setString", kSettable) || !ofType("setString", refs, count, VariableType::string, VariableType::string))
      return Status::error;
    if (setString_ == nullptr) return refuse("fmi2SetString: the FMU declares no variable of this type that can be set");
    return finish("fmi2SetString", setString_(instance_, refs, count, values));
  }
  Status getString(const ValueRef* refs, std::size_t count, const char** values) noexcept override {
    if (!admit("getString", kReadable) || !ofType("getString", refs, count, VariableType::string, VariableType::string))
      return Status::error;
    return finish("fmi2GetString", getString_(instance_, refs, count, values));
  }

  Status exitInitialization() noexcept override {
    if (!admit("exitInitialization", initialization)) return Status::error;
    const Status s = finish("fmi2ExitInitializationMode", exitInitialization_(instance_));
    if (succeeded(s)) phase_ = stepping;
    return s;
  }

  Status doStep(double currentTime, double stepSize) noexcept override {
    if (!admit("doStep", stepping)) return Status::error;
    // The FMU may discard its history only if no state can be restored.
    const Status s = finish("fmi2DoStep", doStep_(instance_, currentTime, stepSize,
                                                  info().canGetAndSetState ? fmi2False : fmi2True));
    if (s != Status::discard) return s;
    phase_ = stepFailed;
    // A discarded step may be the FMU's request to end the simulation (FMI 2.0 §4.2.3).
    fmi2Boolean terminated = fmi2False;
    if (booleanStatus_(instance_, fmi2Terminated, &terminated) == fmi2OK && terminated)
      refuse("fmi2DoStep returned discard: the FMU asks to end the simulation (fmi2Terminated) at t = " +
             std::to_string(currentTime + stepSize) + " s");
    return s;
  }

  Status terminate() noexcept override {
    if (terminatedWithoutCall()) return Status::ok;
    if (!admit("terminate", stepping | stepFailed)) return Status::error;
    const Status s = finish("fmi2Terminate", terminate_(instance_));
    if (succeeded(s)) phase_ = terminated;
    return s;
  }

  Status saveState(ComponentState& state) noexcept override {
    if (!info().canGetAndSetState) return refuse("saveState: the FMU cannot get and serialize its state");
    if (!admit("saveState", stepping)) return Status::error;
    fmi2FMUstate fmuState = nullptr;
    Status s = finish("fmi2GetFMUstate", getState_(instance_, &fmuState));
    std::size_t size = 0;
    if (succeeded(s)) s = finish("fmi2SerializedFMUstateSize", stateSize_(instance_, fmuState, &size));
    std::vector<unsigned char> bytes(size);
    if (succeeded(s))
      s = finish("fmi2SerializeFMUstate",
                 serialize_(instance_, fmuState, reinterpret_cast<fmi2Byte*>(bytes.data()), size));
    if (fmuState != nullptr && phase_ != fatal) freeState_(instance_, &fmuState);
    if (succeeded(s)) packState(bytes.data(), size, state);
    return s;
  }

  Status restoreState(const ComponentState& state) noexcept override {
    if (!info().canGetAndSetState) return refuse("restoreState: the FMU cannot get and serialize its state");
    if (!admit("restoreState", stepping | stepFailed | error)) return Status::error;
    std::vector<unsigned char> bytes;
    if (!unpackState(state, bytes)) return refuse("restoreState: the state was not saved by this FMU component");
    fmi2FMUstate fmuState = nullptr;
    Status s = finish("fmi2DeSerializeFMUstate",
                      deserialize_(instance_, reinterpret_cast<const fmi2Byte*>(bytes.data()), bytes.size(), &fmuState));
    if (succeeded(s)) s = finish("fmi2SetFMUstate", setState_(instance_, fmuState));
    if (fmuState != nullptr && phase_ != fatal) freeState_(instance_, &fmuState);
    if (succeeded(s)) phase_ = stepping;
    return s;
  }

 private:
  fmi2CallbackFunctions callbacks_{};  // the FMU keeps a pointer to it
  fmi2Component instance_ = nullptr;
  fmi2FreeInstanceFunction* free_ = nullptr;
  fmi2SetupExperimentFunction* setup_ = nullptr;
  fmi2ComponentFunction* enterInitialization_ = nullptr;
  fmi2ComponentFunction* exitInitialization_ = nullptr;
  fmi2ComponentFunction* terminate_ = nullptr;
  fmi2GetRealFunction* get_ = nullptr;
  fmi2SetRealFunction* set_ = nullptr;
  fmi2GetIntegerFunction* getInteger_ = nullptr;
  fmi2SetIntegerFunction* setInteger_ = nullptr;
  fmi2GetBooleanFunction* getBoolean_ = nullptr;
  fmi2SetBooleanFunction* setBoolean_ = nullptr;
  fmi2GetStringFunction* getString_ = nullptr;
  fmi2SetStringFunction* setString_ = nullptr;
  std::vector<fmi2Integer> integers_;  // Integer and Boolean values in FMI 2.0's int

  bool reserve(std::size_t count) noexcept {
    try {
      if (integers_.size() < count) integers_.resize(count);
      return true;
    } catch (...) {
      refuse("out of memory");
      return false;
    }
  }
  fmi2DoStepFunction* doStep_ = nullptr;
  fmi2GetBooleanStatusFunction* booleanStatus_ = nullptr;
  fmi2GetFMUstateFunction* getState_ = nullptr;
  fmi2SetFMUstateFunction* setState_ = nullptr;
  fmi2FreeFMUstateFunction* freeState_ = nullptr;
  fmi2SerializedFMUstateSizeFunction* stateSize_ = nullptr;
  fmi2SerializeFMUstateFunction* serialize_ = nullptr;
  fmi2DeSerializeFMUstateFunction* deserialize_ = nullptr;
};

}  // namespace

std::unique_ptr<Component> makeFmu2Component(FmuComponent::Context context, FmuDescription description,
                                             TemporaryFolder folder, SharedObject binary) {
  return std::make_unique<Fmu2Component>(std::move(context), std::move(description), std::move(folder),
                                         std::move(binary));
}

}  // namespace mechsim::fmi
