// An FMI 3.0 Co-Simulation FMU as a Component (fmu_component.hpp has the phases).
#include "fmu_components.hpp"
#include "mechsim/fmi/fmi3.h"

namespace mechsim::fmi {

namespace {

void logMessage(fmi3InstanceEnvironment environment, fmi3Status status, fmi3String category, fmi3String message) {
  static_cast<FmuComponent*>(environment)->logged(status, category, message);
}

class Fmu3Component final : public FmuComponent {
 public:
  Fmu3Component(Context context, FmuDescription description, TemporaryFolder unzipped, SharedObject library)
      : FmuComponent(std::move(context), std::move(description), std::move(unzipped), std::move(library)) {
    const SharedObject& b = this->binary();
    const char* version = b.function<fmi3GetVersionFunction>("fmi3GetVersion")();
    if (version == nullptr || std::string(version).rfind("3.", 0) != 0)
      throw FmuError("FMU '" + this->context().fmu + "': fmi3GetVersion returned '" + (version ? version : "NULL") +
                     "', but modelDescription.xml says fmiVersion " + this->description().fmiVersionText);
    auto* instantiate = b.function<fmi3InstantiateCoSimulationFunction>("fmi3InstantiateCoSimulation");
    free_ = b.function<fmi3FreeInstanceFunction>("fmi3FreeInstance");
    enterInitialization_ = b.function<fmi3EnterInitializationModeFunction>("fmi3EnterInitializationMode");
    exitInitialization_ = b.function<fmi3InstanceFunction>("fmi3ExitInitializationMode");
    terminate_ = b.function<fmi3InstanceFunction>("fmi3Terminate");
    get_ = b.function<fmi3GetFloat64Function>("fmi3GetFloat64");
    set_ = b.function<fmi3SetFloat64Function>("fmi3SetFloat64");
    // The functions of the other types only where variables need them (a get-only FMU need not set).
    using T = VariableType;
    if (has(T::int64, T::enumeration, false)) getInt64_ = b.function<fmi3GetInt64Function>("fmi3GetInt64");
    if (has(T::int64, T::enumeration, true)) setInt64_ = b.function<fmi3SetInt64Function>("fmi3SetInt64");
    if (has(T::boolean, T::boolean, false)) getBoolean_ = b.function<fmi3GetBooleanFunction>("fmi3GetBoolean");
    if (has(T::boolean, T::boolean, true)) setBoolean_ = b.function<fmi3SetBooleanFunction>("fmi3SetBoolean");
    if (has(T::string, T::string, false)) getString_ = b.function<fmi3GetStringFunction>("fmi3GetString");
    if (has(T::string, T::string, true)) setString_ = b.function<fmi3SetStringFunction>("fmi3SetString");
    doStep_ = b.function<fmi3DoStepFunction>("fmi3DoStep");
    if (info().canGetAndSetState) {
      getState_ = b.function<fmi3GetFMUStateFunction>("fmi3GetFMUState");
      setState_ = b.function<fmi3SetFMUStateFunction>("fmi3SetFMUState");
      freeState_ = b.function<fmi3FreeFMUStateFunction>("fmi3FreeFMUState");
      stateSize_ = b.function<fmi3SerializedFMUStateSizeFunction>("fmi3SerializedFMUStateSize");
      serialize_ = b.function<fmi3SerializeFMUStateFunction>("fmi3SerializeFMUState");
      deserialize_ = b.function<fmi3DeserializeFMUStateFunction>("fmi3DeserializeFMUState");
    }
    // The standard's resourcePath: the resources folder with a trailing separator, NULL if none.
    const auto resources = folder() / "resources";
    std::error_code ec;
    const std::string path = std::filesystem::is_directory(resources, ec) ? resources.string() + "/" : "";
    instance_ = instantiate(this->context().instanceName.c_str(), this->description().instantiationToken.c_str(),
                            path.empty() ? nullptr : path.c_str(), false, true, false, false, nullptr, 0, this,
                            logMessage, nullptr);
    if (instance_ == nullptr) throw FmuError(instantiationFailed("fmi3InstantiateCoSimulation"));
  }

  ~Fmu3Component() override {
    if (phase_ != fatal) free_(instance_);
  }

  Status setReal(const ValueRef* refs, std::size_t count, const double* values) noexcept override {
    if (!admit("setReal", kSettable) || !finite(refs, count, values)) return Status::error;
    return finish("fmi3SetFloat64", set_(instance_, refs, count, values, count));
  }

  Status getReal(const ValueRef* refs, std::size_t count, double* values) noexcept override {
    if (!admit("getReal", kReadable)) return Status::error;
    return finish("fmi3GetFloat64", get_(instance_, refs, count, values, count));
  }

  // Enumerations go through fmi3Get/SetInt64 (FMI 3.0 §2.4.7.4); fmi3Boolean is bool.
  Status setInt64(const ValueRef* refs, std::size_t count, const std::int64_t* values) noexcept override {
    if (!admit("setInt64", kSettable) || !ofType("setInt64", refs, count, VariableType::int64, VariableType::enumeration) ||
        !validItems("setInt64", refs, count, values))
      return Status::error;
    if (setInt64_ == nullptr) return refuse("fmi3SetInt64: the FMU declares no variable of this type that can be set");
    return finish("fmi3SetInt64", setInt64_(instance_, refs, count, values, count));
  }
  Status getInt64(const ValueRef* refs, std::size_t count, std::int64_t* values) noexcept override {
    if (!admit("getInt64", kReadable) || !ofType("getInt64", refs, count, VariableType::int64, VariableType::enumeration))
      return Status::error;
    return finish("fmi3GetInt64", getInt64_(instance_, refs, count, values, count));
  }
  Status setBoolean(const ValueRef* refs, std::size_t count, const bool* values) noexcept override {
    if (!admit("setBoolean", kSettable) || !ofType("setBoolean", refs, count, VariableType::boolean, VariableType::boolean))
      return Status::error;
    if (setBoolean_ == nullptr) return refuse("fmi3SetBoolean: the FMU declares no variable of this type that can be set");
    return finish("fmi3SetBoolean", setBoolean_(instance_, refs, count, values, count));
  }
  Status getBoolean(const ValueRef* refs, std::size_t count, bool* values) noexcept override {
    if (!admit("getBoolean", kReadable) || !ofType("getBoolean", refs, count, VariableType::boolean, VariableType::boolean))
      return Status::error;
    return finish("fmi3GetBoolean", getBoolean_(instance_, refs, count, values, count));
  }
  Status setString(const ValueRef* refs, std::size_t count, const char* const* values) noexcept override {
    if (!admit("setString", kSettable) || !ofType("setString", refs, count, VariableType::string, VariableType::string))
      return Status::error;
    if (setString_ == nullptr) return refuse("fmi3SetString: the FMU declares no variable of this type that can be set");
    return finish("fmi3SetString", setString_(instance_, refs, count, values, count));
  }
  Status getString(const ValueRef* refs, std::size_t count, const char** values) noexcept override {
    if (!admit("getString", kReadable) || !ofType("getString", refs, count, VariableType::string, VariableType::string))
      return Status::error;
    return finish("fmi3GetString", getString_(instance_, refs, count, values, count));
  }

  Status enterInitialization(double tolerance, double startTime, double stopTime) noexcept override {
    if (!admit("enterInitialization", instantiated)) return Status::error;
    const Status s = finish("fmi3EnterInitializationMode",
                            enterInitialization_(instance_, true, tolerance, startTime, true, stopTime));
    if (succeeded(s)) phase_ = initialization;
    return s;
  }

  Status exitInitialization() noexcept override {
    if (!admit("exitInitialization", initialization)) return Status::error;
    const Status s = finish("fmi3ExitInitializationMode", exitInitialization_(instance_));
    if (succeeded(s)) phase_ = stepping;
    return s;
  }

  Status doStep(double currentTime, double stepSize) noexcept override {
    if (!admit("doStep", stepping)) return Status::error;
    bool eventHandlingNeeded = false, terminateSimulation = false, earlyReturn = false;
    double lastSuccessfulTime = currentTime;
    // The FMU may discard its history only if no state can be restored.
    const Status s = finish("fmi3DoStep", doStep_(instance_, currentTime, stepSize, !info().canGetAndSetState,
                                                  &eventHandlingNeeded, &terminateSimulation, &earlyReturn,
                                                  &lastSuccessfulTime));
    if (succeeded(s) && terminateSimulation) {
      phase_ = error;
      return refuse("fmi3DoStep: the FMU asks to end the simulation (terminateSimulation) at t = " +
                    std::to_string(lastSuccessfulTime) + " s");
    }
    return s;
  }

  Status terminate() noexcept override {
    if (terminatedWithoutCall()) return Status::ok;
    if (!admit("terminate", stepping)) return Status::error;
    const Status s = finish("fmi3Terminate", terminate_(instance_));
    if (succeeded(s)) phase_ = terminated;
    return s;
  }

  Status saveState(ComponentState& state) noexcept override {
    if (!info().canGetAndSetState) return refuse("saveState: the FMU cannot get and serialize its state");
    if (!admit("saveState", stepping)) return Status::error;
    fmi3FMUState fmuState = nullptr;
    Status s = finish("fmi3GetFMUState", getState_(instance_, &fmuState));
    std::size_t size = 0;
    if (succeeded(s)) s = finish("fmi3SerializedFMUStateSize", stateSize_(instance_, fmuState, &size));
    std::vector<unsigned char> bytes(size);
    if (succeeded(s)) s = finish("fmi3SerializeFMUState", serialize_(instance_, fmuState, bytes.data(), size));
    if (fmuState != nullptr && phase_ != fatal) freeState_(instance_, &fmuState);
    if (succeeded(s)) packState(bytes.data(), size, state);
    return s;
  }

  Status restoreState(const ComponentState& state) noexcept override {
    if (!info().canGetAndSetState) return refuse("restoreState: the FMU cannot get and serialize its state");
    if (!admit("restoreState", stepping | error)) return Status::error;
    std::vector<unsigned char> bytes;
    if (!unpackState(state, bytes)) return refuse("restoreState: the state was not saved by this FMU component");
    fmi3FMUState fmuState = nullptr;
    Status s = finish("fmi3DeserializeFMUState", deserialize_(instance_, bytes.data(), bytes.size(), &fmuState));
    if (succeeded(s)) s = finish("fmi3SetFMUState", setState_(instance_, fmuState));
    if (fmuState != nullptr && phase_ != fatal) freeState_(instance_, &fmuState);
    if (succeeded(s)) phase_ = stepping;
    return s;
  }

 private:
  fmi3Instance instance_ = nullptr;
  fmi3FreeInstanceFunction* free_ = nullptr;
  fmi3EnterInitializationModeFunction* enterInitialization_ = nullptr;
  fmi3InstanceFunction* exitInitialization_ = nullptr;
  fmi3InstanceFunction* terminate_ = nullptr;
  fmi3GetFloat64Function* get_ = nullptr;
  fmi3SetFloat64Function* set_ = nullptr;
  fmi3GetInt64Function* getInt64_ = nullptr;
  fmi3SetInt64Function* setInt64_ = nullptr;
  fmi3GetBooleanFunction* getBoolean_ = nullptr;
  fmi3SetBooleanFunction* setBoolean_ = nullptr;
  fmi3GetStringFunction* getString_ = nullptr;
  fmi3SetStringFunction* setString_ = nullptr;
  fmi3DoStepFunction* doStep_ = nullptr;
  fmi3GetFMUStateFunction* getState_ = nullptr;
  fmi3SetFMUStateFunction* setState_ = nullptr;
  fmi3FreeFMUStateFunction* freeState_ = nullptr;
  fmi3SerializedFMUStateSizeFunction* stateSize_ = nullptr;
  fmi3SerializeFMUStateFunction* serialize_ = nullptr;
  fmi3DeserializeFMUStateFunction* deserialize_ = nullptr;
};

}  // namespace

std::unique_ptr<Component> makeFmu3Component(FmuComponent::Context context, FmuDescription description,
                                             TemporaryFolder folder, SharedObject binary) {
  return std::make_unique<Fmu3Component>(std::move(context), std::move(description), std::move(folder),
                                         std::move(binary));
}

}  // namespace mechsim::fmi
