// The FMI 2.0 C API of an exported FMU: the common and the Co-Simulation functions (FMI 2.0 §2.1 and
// §4.2). Model Exchange, directional derivatives, input/output derivatives and asynchronous steps are
// refused with the reason in the log.
#include <climits>
#include <cstdint>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "fmu_instance.hpp"
#include "mechsim/fmi/fmi2.h"
#include "resource_location.hpp"

#define MECHSIM_FMI_EXPORT __attribute__((visibility("default")))

using mechsim::Status;
using mechsim::fmi::Call;
using mechsim::fmi::FmuInstance;

namespace {

FmuInstance* self(fmi2Component c) { return static_cast<FmuInstance*>(c); }
fmi2Status status(Status s) { return static_cast<fmi2Status>(s); }

fmi2Status unsupported(fmi2Component c, const char* function, const char* why) {
  return c ? status(self(c)->unsupported(function, why)) : fmi2Error;
}

template <class Body>
fmi2Status guarded(fmi2Component c, const char* function, Body&& body) noexcept {
  if (c == nullptr) return fmi2Error;
  try {
    return status(body(*self(c)));
  } catch (const std::exception& e) {
    return status(self(c)->refuse(function, e.what()));
  }
}

}  // namespace

extern "C" {

MECHSIM_FMI_EXPORT fmi2GetTypesPlatformFunction fmi2GetTypesPlatform;
MECHSIM_FMI_EXPORT fmi2GetVersionFunction fmi2GetVersion;
MECHSIM_FMI_EXPORT fmi2SetDebugLoggingFunction fmi2SetDebugLogging;
MECHSIM_FMI_EXPORT fmi2InstantiateFunction fmi2Instantiate;
MECHSIM_FMI_EXPORT fmi2FreeInstanceFunction fmi2FreeInstance;
MECHSIM_FMI_EXPORT fmi2SetupExperimentFunction fmi2SetupExperiment;
MECHSIM_FMI_EXPORT fmi2ComponentFunction fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2Terminate,
    fmi2Reset, fmi2CancelStep;
MECHSIM_FMI_EXPORT fmi2GetRealFunction fmi2GetReal;
MECHSIM_FMI_EXPORT fmi2GetIntegerFunction fmi2GetInteger;
MECHSIM_FMI_EXPORT fmi2GetBooleanFunction fmi2GetBoolean;
MECHSIM_FMI_EXPORT fmi2GetStringFunction fmi2GetString;
MECHSIM_FMI_EXPORT fmi2SetRealFunction fmi2SetReal;
MECHSIM_FMI_EXPORT fmi2SetIntegerFunction fmi2SetInteger;
MECHSIM_FMI_EXPORT fmi2SetBooleanFunction fmi2SetBoolean;
MECHSIM_FMI_EXPORT fmi2SetStringFunction fmi2SetString;
MECHSIM_FMI_EXPORT fmi2GetFMUstateFunction fmi2GetFMUstate;
MECHSIM_FMI_EXPORT fmi2SetFMUstateFunction fmi2SetFMUstate;
MECHSIM_FMI_EXPORT fmi2FreeFMUstateFunction fmi2FreeFMUstate;
MECHSIM_FMI_EXPORT fmi2SerializedFMUstateSizeFunction fmi2SerializedFMUstateSize;
MECHSIM_FMI_EXPORT fmi2SerializeFMUstateFunction fmi2SerializeFMUstate;
MECHSIM_FMI_EXPORT fmi2DeSerializeFMUstateFunction fmi2DeSerializeFMUstate;
MECHSIM_FMI_EXPORT fmi2GetDirectionalDerivativeFunction fmi2GetDirectionalDerivative;
MECHSIM_FMI_EXPORT fmi2SetRealInputDerivativesFunction fmi2SetRealInputDerivatives;
MECHSIM_FMI_EXPORT fmi2GetRealOutputDerivativesFunction fmi2GetRealOutputDerivatives;
MECHSIM_FMI_EXPORT fmi2DoStepFunction fmi2DoStep;
MECHSIM_FMI_EXPORT fmi2GetStatusFunction fmi2GetStatus;
MECHSIM_FMI_EXPORT fmi2GetRealStatusFunction fmi2GetRealStatus;
MECHSIM_FMI_EXPORT fmi2GetIntegerStatusFunction fmi2GetIntegerStatus;
MECHSIM_FMI_EXPORT fmi2GetBooleanStatusFunction fmi2GetBooleanStatus;
MECHSIM_FMI_EXPORT fmi2GetStringStatusFunction fmi2GetStringStatus;

const char* fmi2GetTypesPlatform(void) { return "default"; }
const char* fmi2GetVersion(void) { return "2.0"; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories, const fmi2String categories[]) {
  return guarded(c, "fmi2SetDebugLogging", [&](FmuInstance& i) {
    return i.setDebugLogging("fmi2SetDebugLogging", loggingOn != fmi2False, nCategories, categories);
  });
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions* functions,
                              fmi2Boolean, fmi2Boolean loggingOn) {
  const std::string name = instanceName ? instanceName : "";
  const fmi2CallbackLogger logger = functions ? functions->logger : nullptr;
  const fmi2ComponentEnvironment env = functions ? functions->componentEnvironment : nullptr;
  auto logError = [&](const std::string& message) {
    if (logger) logger(env, name.c_str(), fmi2Error, "logStatusError", "%s", message.c_str());
  };
  if (fmuType != fmi2CoSimulation) {
    logError("fmi2Instantiate '" + name + "': fmuType must be fmi2CoSimulation: this FMU is Co-Simulation only");
    return nullptr;
  }
  try {
    FmuInstance::Setup setup;
    setup.fmiVersion = 2;
    setup.instanceName = name;
    setup.instantiationToken = fmuGUID ? fmuGUID : "";
    setup.resourceFolder = mechsim::fmi::resourceFolder(fmuResourceLocation, true);
    setup.loggingOn = loggingOn != fmi2False;
    if (logger)
      setup.log = [logger, env, name](Status s, const char* category, const std::string& message) {
        logger(env, name.c_str(), status(s), category, "%s", message.c_str());
      };
    return FmuInstance::instantiate(setup).release();
  } catch (const std::exception& e) {
    logError("fmi2Instantiate '" + name + "': " + e.what());
    return nullptr;
  }
}

void fmi2FreeInstance(fmi2Component c) { delete self(c); }

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance, fmi2Real startTime,
                               fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
  return guarded(c, "fmi2SetupExperiment", [&](FmuInstance& i) {
    return i.setupExperiment("fmi2SetupExperiment", toleranceDefined != fmi2False, tolerance, startTime,
                             stopTimeDefined != fmi2False, stopTime);
  });
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2EnterInitializationMode", [](FmuInstance& i) {
    return i.enterInitializationWithStoredExperiment("fmi2EnterInitializationMode");
  });
}
fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2ExitInitializationMode",
                 [](FmuInstance& i) { return i.exitInitialization("fmi2ExitInitializationMode"); });
}
fmi2Status fmi2Terminate(fmi2Component c) {
  return guarded(c, "fmi2Terminate", [](FmuInstance& i) { return i.terminate("fmi2Terminate"); });
}
fmi2Status fmi2Reset(fmi2Component c) {
  return guarded(c, "fmi2Reset", [](FmuInstance& i) { return i.reset("fmi2Reset"); });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
  return guarded(c, "fmi2GetReal", [&](FmuInstance& i) { return i.getFloat64("fmi2GetReal", vr, nvr, value, nvr); });
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
  return guarded(c, "fmi2SetReal", [&](FmuInstance& i) { return i.setFloat64("fmi2SetReal", vr, nvr, value, nvr); });
}

// FMI 2.0 Integer (Int64 and Enumeration variables, within 32 bits) and Boolean are ints; they are
// converted to the component's std::int64_t and bool.
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
  return guarded(c, "fmi2GetInteger", [&](FmuInstance& i) {
    std::vector<std::int64_t> values(nvr);
    const Status s = i.getInt64("fmi2GetInteger", vr, nvr, value == nullptr ? nullptr : values.data(), nvr);
    if (succeeded(s))
      for (std::size_t k = 0; k < nvr; ++k) {
        if (values[k] < INT_MIN || values[k] > INT_MAX)
          return i.refuse("fmi2GetInteger", i.variableText(vr[k]) + " holds " + std::to_string(values[k]) +
                                                ", beyond the 32 bits of an fmi2Integer");
        value[k] = static_cast<fmi2Integer>(values[k]);
      }
    return s;
  });
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
  return guarded(c, "fmi2SetInteger", [&](FmuInstance& i) {
    std::vector<std::int64_t> values(value == nullptr ? 0 : nvr);
    for (std::size_t k = 0; k < values.size(); ++k) values[k] = value[k];
    return i.setInt64("fmi2SetInteger", vr, nvr, value == nullptr ? nullptr : values.data(), nvr);
  });
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
  return guarded(c, "fmi2GetBoolean", [&](FmuInstance& i) {
    std::unique_ptr<bool[]> values(new bool[nvr + 1]);
    const Status s = i.getBoolean("fmi2GetBoolean", vr, nvr, value == nullptr ? nullptr : values.get(), nvr);
    if (succeeded(s))
      for (std::size_t k = 0; k < nvr; ++k) value[k] = values[k] ? fmi2True : fmi2False;
    return s;
  });
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
  return guarded(c, "fmi2SetBoolean", [&](FmuInstance& i) {
    std::unique_ptr<bool[]> values(new bool[nvr + 1]);
    for (std::size_t k = 0; value != nullptr && k < nvr; ++k) values[k] = value[k] != fmi2False;
    return i.setBoolean("fmi2SetBoolean", vr, nvr, value == nullptr ? nullptr : values.get(), nvr);
  });
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
  return guarded(c, "fmi2GetString", [&](FmuInstance& i) { return i.getString("fmi2GetString", vr, nvr, value, nvr); });
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
  return guarded(c, "fmi2SetString", [&](FmuInstance& i) { return i.setString("fmi2SetString", vr, nvr, value, nvr); });
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return guarded(c, "fmi2GetFMUstate", [&](FmuInstance& i) { return i.getFmuState("fmi2GetFMUstate", state); });
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
  return guarded(c, "fmi2SetFMUstate", [&](FmuInstance& i) { return i.setFmuState("fmi2SetFMUstate", state); });
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return guarded(c, "fmi2FreeFMUstate", [&](FmuInstance& i) { return i.freeFmuState("fmi2FreeFMUstate", state); });
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t* size) {
  return guarded(c, "fmi2SerializedFMUstateSize",
                 [&](FmuInstance& i) { return i.serializedSize("fmi2SerializedFMUstateSize", state, size); });
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[], size_t size) {
  return guarded(c, "fmi2SerializeFMUstate", [&](FmuInstance& i) {
    return i.serialize("fmi2SerializeFMUstate", state, reinterpret_cast<unsigned char*>(bytes), size);
  });
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate* state) {
  return guarded(c, "fmi2DeSerializeFMUstate", [&](FmuInstance& i) {
    return i.deserialize("fmi2DeSerializeFMUstate", reinterpret_cast<const unsigned char*>(bytes), size, state);
  });
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2ValueReference[],
                                        size_t, const fmi2Real[], fmi2Real[]) {
  return unsupported(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative is false");
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[],
                                       const fmi2Real[]) {
  return unsupported(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs is false");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[],
                                        fmi2Real[]) {
  return unsupported(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder is 0");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean) {
  return guarded(c, "fmi2DoStep", [&](FmuInstance& i) {
    return i.doStep("fmi2DoStep", currentCommunicationPoint, communicationStepSize, nullptr);
  });
}
fmi2Status fmi2CancelStep(fmi2Component c) {
  return unsupported(c, "fmi2CancelStep", "canRunAsynchronuously is false: fmi2DoStep never returns fmi2Pending");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status* value) {
  if (s != fmi2DoStepStatus) return unsupported(c, "fmi2GetStatus", "only fmi2DoStepStatus is provided");
  return guarded(c, "fmi2GetStatus", [&](FmuInstance& i) {
    Status last = Status::ok;
    const Status r = i.lastStepStatus("fmi2GetStatus", &last);
    if (r == Status::ok && value) *value = status(last);
    return r;
  });
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
  if (s != fmi2LastSuccessfulTime) return unsupported(c, "fmi2GetRealStatus", "only fmi2LastSuccessfulTime is provided");
  return guarded(c, "fmi2GetRealStatus", [&](FmuInstance& i) { return i.lastSuccessfulTime("fmi2GetRealStatus", value); });
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
  return unsupported(c, "fmi2GetIntegerStatus", "no integer status is defined for Co-Simulation");
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
  if (s != fmi2Terminated) return unsupported(c, "fmi2GetBooleanStatus", "only fmi2Terminated is provided");
  return guarded(c, "fmi2GetBooleanStatus", [&](FmuInstance& i) {
    bool terminated = false;
    const Status r = i.terminatedStatus("fmi2GetBooleanStatus", &terminated);
    if (r == Status::ok && value) *value = terminated ? fmi2True : fmi2False;
    return r;
  });
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
  return unsupported(c, "fmi2GetStringStatus", "fmi2PendingStatus needs asynchronous steps, which are not provided");
}

}  // extern "C"
