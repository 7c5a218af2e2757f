#pragma once
// One instance of an exported FMU, independent of the FMI version: the component loaded from the
// FMU's resources, the state machine (state_machine.hpp), FMU states and their serialisation, and the
// logger. fmi3_functions.cpp and fmi2_functions.cpp translate the C API onto it; statuses keep the
// numeric values FMI gives them (ok 0 ... fatal 4).
#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <string>

#include "mechsim/component.hpp"
#include "plugin_library.hpp"
#include "state_machine.hpp"

namespace mechsim::fmi {

class FmuInstance {
 public:
  // Delivers one message to the importer's logger (category as in modelDescription.xml).
  using LogFunction = std::function<void(Status status, const char* category, const std::string& message)>;

  struct Setup {
    int fmiVersion = 3;
    std::string instanceName;
    std::string instantiationToken;  // as the importer passed it (may be empty if it passed none)
    std::string resourceFolder;      // the FMU's resources/ folder, with a trailing '/'
    bool loggingOn = false;
    LogFunction log;
  };

  // Loads the plugin, creates the component, applies the export-time parameters and checks the
  // token; on failure logs why (when setup.log is set) and returns nullptr.
  static std::unique_ptr<FmuInstance> instantiate(const Setup& setup) noexcept;

  FmuState state() const noexcept { return state_; }
  double time() const noexcept { return time_; }

  Status setDebugLogging(const char* function, bool loggingOn, std::size_t nCategories, const char* const categories[]);
  // FMI 2.0 fmi2SetupExperiment: kept until enterInitialization.
  Status setupExperiment(const char* function, bool toleranceDefined, double tolerance, double startTime,
                         bool stopTimeDefined, double stopTime);
  // FMI 3.0 passes the experiment here; FMI 2.0 passes the stored one (useStoredExperiment).
  Status enterInitialization(const char* function, bool toleranceDefined, double tolerance, double startTime,
                             bool stopTimeDefined, double stopTime);
  Status enterInitializationWithStoredExperiment(const char* function);
  Status exitInitialization(const char* function);
  // lastSuccessfulTime: t + h after a completed step, t otherwise (may be null).
  Status doStep(const char* function, double currentTime, double stepSize, double* lastSuccessfulTime);
  Status terminate(const char* function);
  Status reset(const char* function);

  Status getFloat64(const char* function, const ValueRef* refs, std::size_t nRefs, double* values, std::size_t nValues);
  Status setFloat64(const char* function, const ValueRef* refs, std::size_t nRefs, const double* values,
                    std::size_t nValues);
  // Int64 and Enumeration (FMI 3.0 Int64, FMI 2.0 Integer), Boolean and String variables.
  Status getInt64(const char* function, const ValueRef* refs, std::size_t nRefs, std::int64_t* values, std::size_t nValues);
  Status setInt64(const char* function, const ValueRef* refs, std::size_t nRefs, const std::int64_t* values,
                  std::size_t nValues);
  Status getBoolean(const char* function, const ValueRef* refs, std::size_t nRefs, bool* values, std::size_t nValues);
  Status setBoolean(const char* function, const ValueRef* refs, std::size_t nRefs, const bool* values, std::size_t nValues);
  Status getString(const char* function, const ValueRef* refs, std::size_t nRefs, const char** values, std::size_t nValues);
  Status setString(const char* function, const ValueRef* refs, std::size_t nRefs, const char* const* values,
                   std::size_t nValues);
  // Get/set of a variable type the component contract has none of: ok for an empty list, else an
  // error naming the first value reference.
  Status accessMissingType(const char* function, Call call, const char* type, const ValueRef* refs, std::size_t nRefs);

  Status getFmuState(const char* function, void** fmuState);
  Status setFmuState(const char* function, const void* fmuState);
  Status freeFmuState(const char* function, void** fmuState);
  Status serializedSize(const char* function, const void* fmuState, std::size_t* size);
  Status serialize(const char* function, const void* fmuState, unsigned char* bytes, std::size_t size);
  Status deserialize(const char* function, const unsigned char* bytes, std::size_t size, void** fmuState);

  // FMI 2.0 fmi2GetStatus / fmi2GetRealStatus / fmi2GetBooleanStatus.
  Status lastStepStatus(const char* function, Status* status);
  Status lastSuccessfulTime(const char* function, double* time);
  Status terminatedStatus(const char* function, bool* terminated);

  // A function this FMU does not provide: logs `why` and returns error; the state does not change.
  Status unsupported(const char* function, const std::string& why);
  // A call the state machine refuses, or a bad argument: logs and returns error, state unchanged.
  Status refuse(const char* function, const std::string& why);
  // "Int64 'total' (value reference 4)", for messages about one variable.
  std::string variableText(ValueRef ref) const;

 private:
  FmuInstance(const Setup& setup, std::unique_ptr<PluginLibrary> library, FmuManifest manifest);
  void createComponent();
  bool admit(Call call, const char* function);
  // The checks of a typed get/set (state, sizes, null arrays, `time` is Float64), then `call`.
  template <class Values, class Body>
  Status access(const char* function, Call call, const ValueRef* refs, std::size_t nRefs, Values values,
                std::size_t nValues, Body&& body);
  // Logs a component status other than ok and moves to the error or fatal state as FMI prescribes.
  Status outcome(const char* function, Status status);
  void log(Status status, const std::string& message) const;

  Setup setup_;
  std::unique_ptr<PluginLibrary> library_;
  FmuManifest manifest_;
  std::unique_ptr<Component> component_;
  ValueRef timeRef_ = 0;  // the independent variable `time`: the reference after the component's last
  FmuState state_ = FmuState::instantiated;
  double time_ = 0.0;
  Status lastStep_ = Status::ok;
  bool loggingOn_ = false;
  std::set<std::string> categories_;  // enabled categories; empty: all
  struct Experiment {
    bool toleranceDefined = false;
    double tolerance = 0.0;
    double startTime = 0.0;
    bool stopTimeDefined = false;
    double stopTime = 0.0;
  } experiment_;
};

}  // namespace mechsim::fmi
