// The FMI 3.0 C API of an exported FMU: every function of the standard's list (FMI 3.0 §2.2-§5). Co-
// Simulation is translated onto FmuInstance; Model Exchange, Scheduled Execution, clocks, event mode,
// configuration mode and derivatives are refused with the reason in the log.
#include <exception>
#include <string>

#include "fmu_instance.hpp"
#include "mechsim/fmi/fmi3.h"
#include "resource_location.hpp"

#define MECHSIM_FMI_EXPORT __attribute__((visibility("default")))

using mechsim::Status;
using mechsim::fmi::Call;
using mechsim::fmi::FmuInstance;

namespace {

FmuInstance* self(fmi3Instance instance) { return static_cast<FmuInstance*>(instance); }
fmi3Status status(Status s) { return static_cast<fmi3Status>(s); }

fmi3Status unsupported(fmi3Instance instance, const char* function, const char* why) {
  return instance ? status(self(instance)->unsupported(function, why)) : fmi3Error;
}

void logWithout(fmi3InstanceEnvironment env, fmi3LogMessageCallback log, const std::string& message) {
  if (log) log(env, fmi3Error, "logStatusError", message.c_str());
}

// Runs an instance call; an exception (e.g. out of memory) becomes fatal instead of crossing the C API.
template <class Body>
fmi3Status guarded(fmi3Instance instance, const char* function, Body&& body) noexcept {
  if (instance == nullptr) return fmi3Error;
  try {
    return status(body(*self(instance)));
  } catch (const std::exception& e) {
    return status(self(instance)->refuse(function, e.what()));
  }
}

}  // namespace

extern "C" {

MECHSIM_FMI_EXPORT fmi3GetVersionFunction fmi3GetVersion;
MECHSIM_FMI_EXPORT fmi3SetDebugLoggingFunction fmi3SetDebugLogging;
MECHSIM_FMI_EXPORT fmi3InstantiateModelExchangeFunction fmi3InstantiateModelExchange;
MECHSIM_FMI_EXPORT fmi3InstantiateCoSimulationFunction fmi3InstantiateCoSimulation;
MECHSIM_FMI_EXPORT fmi3InstantiateScheduledExecutionFunction fmi3InstantiateScheduledExecution;
MECHSIM_FMI_EXPORT fmi3FreeInstanceFunction fmi3FreeInstance;
MECHSIM_FMI_EXPORT fmi3EnterInitializationModeFunction fmi3EnterInitializationMode;
MECHSIM_FMI_EXPORT fmi3InstanceFunction fmi3ExitInitializationMode, fmi3EnterEventMode, fmi3Terminate, fmi3Reset,
    fmi3EnterConfigurationMode, fmi3ExitConfigurationMode, fmi3EvaluateDiscreteStates, fmi3EnterContinuousTimeMode,
    fmi3EnterStepMode;
MECHSIM_FMI_EXPORT fmi3GetFloat32Function fmi3GetFloat32;
MECHSIM_FMI_EXPORT fmi3GetFloat64Function fmi3GetFloat64;
MECHSIM_FMI_EXPORT fmi3GetInt8Function fmi3GetInt8;
MECHSIM_FMI_EXPORT fmi3GetUInt8Function fmi3GetUInt8;
MECHSIM_FMI_EXPORT fmi3GetInt16Function fmi3GetInt16;
MECHSIM_FMI_EXPORT fmi3GetUInt16Function fmi3GetUInt16;
MECHSIM_FMI_EXPORT fmi3GetInt32Function fmi3GetInt32;
MECHSIM_FMI_EXPORT fmi3GetUInt32Function fmi3GetUInt32;
MECHSIM_FMI_EXPORT fmi3GetInt64Function fmi3GetInt64;
MECHSIM_FMI_EXPORT fmi3GetUInt64Function fmi3GetUInt64;
MECHSIM_FMI_EXPORT fmi3GetBooleanFunction fmi3GetBoolean;
MECHSIM_FMI_EXPORT fmi3GetStringFunction fmi3GetString;
MECHSIM_FMI_EXPORT fmi3GetBinaryFunction fmi3GetBinary;
MECHSIM_FMI_EXPORT fmi3GetClockFunction fmi3GetClock;
MECHSIM_FMI_EXPORT fmi3SetFloat32Function fmi3SetFloat32;
MECHSIM_FMI_EXPORT fmi3SetFloat64Function fmi3SetFloat64;
MECHSIM_FMI_EXPORT fmi3SetInt8Function fmi3SetInt8;
MECHSIM_FMI_EXPORT fmi3SetUInt8Function fmi3SetUInt8;
MECHSIM_FMI_EXPORT fmi3SetInt16Function fmi3SetInt16;
MECHSIM_FMI_EXPORT fmi3SetUInt16Function fmi3SetUInt16;
MECHSIM_FMI_EXPORT fmi3SetInt32Function fmi3SetInt32;
MECHSIM_FMI_EXPORT fmi3SetUInt32Function fmi3SetUInt32;
MECHSIM_FMI_EXPORT fmi3SetInt64Function fmi3SetInt64;
MECHSIM_FMI_EXPORT fmi3SetUInt64Function fmi3SetUInt64;
MECHSIM_FMI_EXPORT fmi3SetBooleanFunction fmi3SetBoolean;
MECHSIM_FMI_EXPORT fmi3SetStringFunction fmi3SetString;
MECHSIM_FMI_EXPORT fmi3SetBinaryFunction fmi3SetBinary;
MECHSIM_FMI_EXPORT fmi3SetClockFunction fmi3SetClock;
MECHSIM_FMI_EXPORT fmi3GetNumberOfVariableDependenciesFunction fmi3GetNumberOfVariableDependencies;
MECHSIM_FMI_EXPORT fmi3GetVariableDependenciesFunction fmi3GetVariableDependencies;
MECHSIM_FMI_EXPORT fmi3GetFMUStateFunction fmi3GetFMUState;
MECHSIM_FMI_EXPORT fmi3SetFMUStateFunction fmi3SetFMUState;
MECHSIM_FMI_EXPORT fmi3FreeFMUStateFunction fmi3FreeFMUState;
MECHSIM_FMI_EXPORT fmi3SerializedFMUStateSizeFunction fmi3SerializedFMUStateSize;
MECHSIM_FMI_EXPORT fmi3SerializeFMUStateFunction fmi3SerializeFMUState;
MECHSIM_FMI_EXPORT fmi3DeserializeFMUStateFunction fmi3DeserializeFMUState;
MECHSIM_FMI_EXPORT fmi3DerivativeFunction fmi3GetDirectionalDerivative, fmi3GetAdjointDerivative;
MECHSIM_FMI_EXPORT fmi3GetIntervalDecimalFunction fmi3GetIntervalDecimal;
MECHSIM_FMI_EXPORT fmi3GetIntervalFractionFunction fmi3GetIntervalFraction;
MECHSIM_FMI_EXPORT fmi3GetShiftDecimalFunction fmi3GetShiftDecimal;
MECHSIM_FMI_EXPORT fmi3GetShiftFractionFunction fmi3GetShiftFraction;
MECHSIM_FMI_EXPORT fmi3SetIntervalDecimalFunction fmi3SetIntervalDecimal;
MECHSIM_FMI_EXPORT fmi3SetIntervalFractionFunction fmi3SetIntervalFraction;
MECHSIM_FMI_EXPORT fmi3SetShiftDecimalFunction fmi3SetShiftDecimal;
MECHSIM_FMI_EXPORT fmi3SetShiftFractionFunction fmi3SetShiftFraction;
MECHSIM_FMI_EXPORT fmi3UpdateDiscreteStatesFunction fmi3UpdateDiscreteStates;
MECHSIM_FMI_EXPORT fmi3CompletedIntegratorStepFunction fmi3CompletedIntegratorStep;
MECHSIM_FMI_EXPORT fmi3SetTimeFunction fmi3SetTime;
MECHSIM_FMI_EXPORT fmi3SetContinuousStatesFunction fmi3SetContinuousStates;
MECHSIM_FMI_EXPORT fmi3GetFloat64ArrayFunction fmi3GetContinuousStateDerivatives, fmi3GetEventIndicators,
    fmi3GetContinuousStates, fmi3GetNominalsOfContinuousStates;
MECHSIM_FMI_EXPORT fmi3GetCountFunction fmi3GetNumberOfEventIndicators, fmi3GetNumberOfContinuousStates;
MECHSIM_FMI_EXPORT fmi3GetOutputDerivativesFunction fmi3GetOutputDerivatives;
MECHSIM_FMI_EXPORT fmi3DoStepFunction fmi3DoStep;
MECHSIM_FMI_EXPORT fmi3ActivateModelPartitionFunction fmi3ActivateModelPartition;

const char* fmi3GetVersion(void) { return "3.0"; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[]) {
  return guarded(instance, "fmi3SetDebugLogging",
                 [&](FmuInstance& i) { return i.setDebugLogging("fmi3SetDebugLogging", loggingOn, nCategories, categories); });
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean,
                                          fmi3InstanceEnvironment env, fmi3LogMessageCallback logMessage) {
  logWithout(env, logMessage, "fmi3InstantiateModelExchange: not supported by this FMU: it is Co-Simulation only");
  return nullptr;
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean,
                                               fmi3InstanceEnvironment env, fmi3LogMessageCallback logMessage,
                                               fmi3ClockUpdateCallback, fmi3LockPreemptionCallback,
                                               fmi3UnlockPreemptionCallback) {
  logWithout(env, logMessage, "fmi3InstantiateScheduledExecution: not supported by this FMU: it is Co-Simulation only");
  return nullptr;
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken,
                                         fmi3String resourcePath, fmi3Boolean, fmi3Boolean loggingOn,
                                         fmi3Boolean eventModeUsed, fmi3Boolean,
                                         const fmi3ValueReference[], size_t nRequiredIntermediateVariables,
                                         fmi3InstanceEnvironment env, fmi3LogMessageCallback logMessage,
                                         fmi3IntermediateUpdateCallback) {
  const std::string name = instanceName ? instanceName : "";
  if (eventModeUsed) {
    logWithout(env, logMessage, "fmi3InstantiateCoSimulation '" + name + "': eventModeUsed: this FMU has no event mode");
    return nullptr;
  }
  if (nRequiredIntermediateVariables > 0) {
    logWithout(env, logMessage, "fmi3InstantiateCoSimulation '" + name +
                                    "': requiredIntermediateVariables: this FMU provides no intermediate update");
    return nullptr;
  }
  try {
    FmuInstance::Setup setup;
    setup.fmiVersion = 3;
    setup.instanceName = name;
    setup.instantiationToken = instantiationToken ? instantiationToken : "";
    setup.resourceFolder = mechsim::fmi::resourceFolder(resourcePath, false);
    setup.loggingOn = loggingOn;
    if (logMessage)
      setup.log = [env, logMessage](Status s, const char* category, const std::string& message) {
        logMessage(env, status(s), category, message.c_str());
      };
    return FmuInstance::instantiate(setup).release();
  } catch (const std::exception& e) {
    logWithout(env, logMessage, "fmi3InstantiateCoSimulation '" + name + "': " + e.what());
    return nullptr;
  }
}

void fmi3FreeInstance(fmi3Instance instance) { delete self(instance); }

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
  return guarded(instance, "fmi3EnterInitializationMode", [&](FmuInstance& i) {
    return i.enterInitialization("fmi3EnterInitializationMode", toleranceDefined, tolerance, startTime,
                                 stopTimeDefined, stopTime);
  });
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) {
  return guarded(instance, "fmi3ExitInitializationMode",
                 [](FmuInstance& i) { return i.exitInitialization("fmi3ExitInitializationMode"); });
}

fmi3Status fmi3Terminate(fmi3Instance instance) {
  return guarded(instance, "fmi3Terminate", [](FmuInstance& i) { return i.terminate("fmi3Terminate"); });
}

fmi3Status fmi3Reset(fmi3Instance instance) {
  return guarded(instance, "fmi3Reset", [](FmuInstance& i) { return i.reset("fmi3Reset"); });
}

fmi3Status fmi3EnterEventMode(fmi3Instance instance) {
  return unsupported(instance, "fmi3EnterEventMode", "hasEventMode is false");
}
fmi3Status fmi3EnterStepMode(fmi3Instance instance) {
  return unsupported(instance, "fmi3EnterStepMode", "there is no event mode to leave (hasEventMode is false)");
}
fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance) {
  return unsupported(instance, "fmi3EnterConfigurationMode", "the FMU has no structural parameters");
}
fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance) {
  return unsupported(instance, "fmi3ExitConfigurationMode", "the FMU has no structural parameters");
}
fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance) {
  return unsupported(instance, "fmi3EvaluateDiscreteStates", "the FMU has no event mode and no clocks");
}
fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance) {
  return unsupported(instance, "fmi3EnterContinuousTimeMode", "Model Exchange is not provided");
}

fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Float64 values[],
                          size_t nValues) {
  return guarded(instance, "fmi3GetFloat64",
                 [&](FmuInstance& i) { return i.getFloat64("fmi3GetFloat64", vr, nvr, values, nValues); });
}

fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Float64 values[],
                          size_t nValues) {
  return guarded(instance, "fmi3SetFloat64",
                 [&](FmuInstance& i) { return i.setFloat64("fmi3SetFloat64", vr, nvr, values, nValues); });
}

// Int64 carries Int64 and Enumeration variables (FMI 3.0 §2.4.7.4); fmi3Boolean is bool and fmi3String
// a const char*, as in the component contract.
#define MECHSIM_FMI3_TYPE(T, E)                                                                                    \
  fmi3Status fmi3Get##T(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, E values[],              \
                        size_t nValues) {                                                                          \
    return guarded(instance, "fmi3Get" #T,                                                                         \
                   [&](FmuInstance& i) { return i.get##T("fmi3Get" #T, vr, nvr, values, nValues); });             \
  }                                                                                                                \
  fmi3Status fmi3Set##T(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const E values[],        \
                        size_t nValues) {                                                                          \
    return guarded(instance, "fmi3Set" #T,                                                                         \
                   [&](FmuInstance& i) { return i.set##T("fmi3Set" #T, vr, nvr, values, nValues); });             \
  }
MECHSIM_FMI3_TYPE(Int64, fmi3Int64)
MECHSIM_FMI3_TYPE(Boolean, fmi3Boolean)
MECHSIM_FMI3_TYPE(String, fmi3String)
#undef MECHSIM_FMI3_TYPE

// Get/set of the types the component contract has no variables of.
#define MECHSIM_FMI3_MISSING_TYPE(T, E)                                                                             \
  fmi3Status fmi3Get##T(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, E[], size_t) {            \
    return guarded(instance, "fmi3Get" #T,                                                                          \
                   [&](FmuInstance& i) { return i.accessMissingType("fmi3Get" #T, Call::getValues, #T, vr, nvr); }); \
  }                                                                                                                 \
  fmi3Status fmi3Set##T(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const E[], size_t) {      \
    return guarded(instance, "fmi3Set" #T,                                                                          \
                   [&](FmuInstance& i) { return i.accessMissingType("fmi3Set" #T, Call::setValues, #T, vr, nvr); }); \
  }
MECHSIM_FMI3_MISSING_TYPE(Float32, fmi3Float32)
MECHSIM_FMI3_MISSING_TYPE(Int8, fmi3Int8)
MECHSIM_FMI3_MISSING_TYPE(UInt8, fmi3UInt8)
MECHSIM_FMI3_MISSING_TYPE(Int16, fmi3Int16)
MECHSIM_FMI3_MISSING_TYPE(UInt16, fmi3UInt16)
MECHSIM_FMI3_MISSING_TYPE(Int32, fmi3Int32)
MECHSIM_FMI3_MISSING_TYPE(UInt32, fmi3UInt32)
MECHSIM_FMI3_MISSING_TYPE(UInt64, fmi3UInt64)
#undef MECHSIM_FMI3_MISSING_TYPE

fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, size_t[], fmi3Binary[],
                         size_t) {
  return guarded(instance, "fmi3GetBinary",
                 [&](FmuInstance& i) { return i.accessMissingType("fmi3GetBinary", Call::getValues, "Binary", vr, nvr); });
}
fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const size_t[],
                         const fmi3Binary[], size_t) {
  return guarded(instance, "fmi3SetBinary",
                 [&](FmuInstance& i) { return i.accessMissingType("fmi3SetBinary", Call::setValues, "Binary", vr, nvr); });
}
fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference[], size_t, fmi3Clock[]) {
  return unsupported(instance, "fmi3GetClock", "the FMU has no clocks");
}
fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference[], size_t, const fmi3Clock[]) {
  return unsupported(instance, "fmi3SetClock", "the FMU has no clocks");
}

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance, fmi3ValueReference, size_t*) {
  return unsupported(instance, "fmi3GetNumberOfVariableDependencies",
                     "providesPerElementDependencies is false; the dependencies are in ModelStructure");
}
fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference, size_t[], fmi3ValueReference[],
                                       size_t[], fmi3DependencyKind[], size_t) {
  return unsupported(instance, "fmi3GetVariableDependencies",
                     "providesPerElementDependencies is false; the dependencies are in ModelStructure");
}

fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState* state) {
  return guarded(instance, "fmi3GetFMUState", [&](FmuInstance& i) { return i.getFmuState("fmi3GetFMUState", state); });
}
fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState state) {
  return guarded(instance, "fmi3SetFMUState", [&](FmuInstance& i) { return i.setFmuState("fmi3SetFMUState", state); });
}
fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState* state) {
  return guarded(instance, "fmi3FreeFMUState", [&](FmuInstance& i) { return i.freeFmuState("fmi3FreeFMUState", state); });
}
fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState state, size_t* size) {
  return guarded(instance, "fmi3SerializedFMUStateSize",
                 [&](FmuInstance& i) { return i.serializedSize("fmi3SerializedFMUStateSize", state, size); });
}
fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState state, fmi3Byte bytes[], size_t size) {
  return guarded(instance, "fmi3SerializeFMUState",
                 [&](FmuInstance& i) { return i.serialize("fmi3SerializeFMUState", state, bytes, size); });
}
fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte bytes[], size_t size, fmi3FMUState* state) {
  return guarded(instance, "fmi3DeserializeFMUState",
                 [&](FmuInstance& i) { return i.deserialize("fmi3DeserializeFMUState", bytes, size, state); });
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance, const fmi3ValueReference[], size_t,
                                        const fmi3ValueReference[], size_t, const fmi3Float64[], size_t, fmi3Float64[],
                                        size_t) {
  return unsupported(instance, "fmi3GetDirectionalDerivative", "providesDirectionalDerivatives is false");
}
fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance, const fmi3ValueReference[], size_t,
                                    const fmi3ValueReference[], size_t, const fmi3Float64[], size_t, fmi3Float64[],
                                    size_t) {
  return unsupported(instance, "fmi3GetAdjointDerivative", "providesAdjointDerivatives is false");
}

fmi3Status fmi3GetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference[], size_t, fmi3Float64[],
                                  fmi3IntervalQualifier[]) {
  return unsupported(instance, "fmi3GetIntervalDecimal", "the FMU has no clocks");
}
fmi3Status fmi3GetIntervalFraction(fmi3Instance instance, const fmi3ValueReference[], size_t, fmi3UInt64[],
                                   fmi3UInt64[], fmi3IntervalQualifier[]) {
  return unsupported(instance, "fmi3GetIntervalFraction", "the FMU has no clocks");
}
fmi3Status fmi3GetShiftDecimal(fmi3Instance instance, const fmi3ValueReference[], size_t, fmi3Float64[]) {
  return unsupported(instance, "fmi3GetShiftDecimal", "the FMU has no clocks");
}
fmi3Status fmi3GetShiftFraction(fmi3Instance instance, const fmi3ValueReference[], size_t, fmi3UInt64[], fmi3UInt64[]) {
  return unsupported(instance, "fmi3GetShiftFraction", "the FMU has no clocks");
}
fmi3Status fmi3SetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference[], size_t, const fmi3Float64[]) {
  return unsupported(instance, "fmi3SetIntervalDecimal", "the FMU has no clocks");
}
fmi3Status fmi3SetIntervalFraction(fmi3Instance instance, const fmi3ValueReference[], size_t, const fmi3UInt64[],
                                   const fmi3UInt64[]) {
  return unsupported(instance, "fmi3SetIntervalFraction", "the FMU has no clocks");
}
fmi3Status fmi3SetShiftDecimal(fmi3Instance instance, const fmi3ValueReference[], size_t, const fmi3Float64[]) {
  return unsupported(instance, "fmi3SetShiftDecimal", "the FMU has no clocks");
}
fmi3Status fmi3SetShiftFraction(fmi3Instance instance, const fmi3ValueReference[], size_t, const fmi3UInt64[],
                                const fmi3UInt64[]) {
  return unsupported(instance, "fmi3SetShiftFraction", "the FMU has no clocks");
}
fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean*, fmi3Boolean*, fmi3Boolean*, fmi3Boolean*,
                                    fmi3Boolean*, fmi3Float64*) {
  return unsupported(instance, "fmi3UpdateDiscreteStates", "the FMU has no event mode");
}

fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance, fmi3Boolean, fmi3Boolean*, fmi3Boolean*) {
  return unsupported(instance, "fmi3CompletedIntegratorStep", "Model Exchange is not provided");
}
fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64) {
  return unsupported(instance, "fmi3SetTime", "Model Exchange is not provided");
}
fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64[], size_t) {
  return unsupported(instance, "fmi3SetContinuousStates", "Model Exchange is not provided");
}
fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance, fmi3Float64[], size_t) {
  return unsupported(instance, "fmi3GetContinuousStateDerivatives", "Model Exchange is not provided");
}
fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64[], size_t) {
  return unsupported(instance, "fmi3GetEventIndicators", "Model Exchange is not provided");
}
fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64[], size_t) {
  return unsupported(instance, "fmi3GetContinuousStates", "Model Exchange is not provided");
}
fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance, fmi3Float64[], size_t) {
  return unsupported(instance, "fmi3GetNominalsOfContinuousStates", "Model Exchange is not provided");
}
fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t*) {
  return unsupported(instance, "fmi3GetNumberOfEventIndicators", "Model Exchange is not provided");
}
fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t*) {
  return unsupported(instance, "fmi3GetNumberOfContinuousStates", "Model Exchange is not provided");
}

fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance, const fmi3ValueReference[], size_t, const fmi3Int32[],
                                    fmi3Float64[], size_t) {
  return unsupported(instance, "fmi3GetOutputDerivatives", "maxOutputDerivativeOrder is 0");
}

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint, fmi3Float64 communicationStepSize,
                      fmi3Boolean, fmi3Boolean* eventHandlingNeeded, fmi3Boolean* terminateSimulation,
                      fmi3Boolean* earlyReturn, fmi3Float64* lastSuccessfulTime) {
  if (eventHandlingNeeded) *eventHandlingNeeded = false;
  if (terminateSimulation) *terminateSimulation = false;
  if (earlyReturn) *earlyReturn = false;
  return guarded(instance, "fmi3DoStep", [&](FmuInstance& i) {
    return i.doStep("fmi3DoStep", currentCommunicationPoint, communicationStepSize, lastSuccessfulTime);
  });
}

fmi3Status fmi3ActivateModelPartition(fmi3Instance instance, fmi3ValueReference, fmi3Float64) {
  return unsupported(instance, "fmi3ActivateModelPartition", "Scheduled Execution is not provided");
}

}  // extern "C"
