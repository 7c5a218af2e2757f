#pragma once
// The functions an FMU binary must export, from the standards' function lists: FMI 3.0 (§2.2, all
// interface types: 3.0.1 requires every function of the list "even if they are only needed for
// interface types or optional capabilities that the FMU does not support") and FMI 2.0 (§2.1, the
// common and the Co-Simulation functions). The export tests check the wrapper binaries against them;
// the conformance kit checks any FMU.
#include <string>
#include <vector>

namespace mechsim::fmi {

inline const std::vector<std::string>& requiredFunctions(int fmiVersion) {
  static const std::vector<std::string> fmi3 = [] {
    std::vector<std::string> names;
    for (const char* f :
         {"GetVersion", "SetDebugLogging", "InstantiateModelExchange", "InstantiateCoSimulation",
          "InstantiateScheduledExecution", "FreeInstance", "EnterInitializationMode", "ExitInitializationMode",
          "EnterEventMode", "Terminate", "Reset", "GetFloat32", "GetFloat64", "GetInt8", "GetUInt8", "GetInt16",
          "GetUInt16", "GetInt32", "GetUInt32", "GetInt64", "GetUInt64", "GetBoolean", "GetString", "GetBinary",
          "GetClock", "SetFloat32", "SetFloat64", "SetInt8", "SetUInt8", "SetInt16", "SetUInt16", "SetInt32",
          "SetUInt32", "SetInt64", "SetUInt64", "SetBoolean", "SetString", "SetBinary", "SetClock",
          "GetNumberOfVariableDependencies", "GetVariableDependencies", "GetFMUState", "SetFMUState",
          "FreeFMUState", "SerializedFMUStateSize", "SerializeFMUState", "DeserializeFMUState",
          "GetDirectionalDerivative", "GetAdjointDerivative", "EnterConfigurationMode", "ExitConfigurationMode",
          "GetIntervalDecimal", "GetIntervalFraction", "GetShiftDecimal", "GetShiftFraction", "SetIntervalDecimal",
          "SetIntervalFraction", "SetShiftDecimal", "SetShiftFraction", "EvaluateDiscreteStates",
          "UpdateDiscreteStates", "EnterContinuousTimeMode", "CompletedIntegratorStep", "SetTime",
          "SetContinuousStates", "GetContinuousStateDerivatives", "GetEventIndicators", "GetContinuousStates",
          "GetNominalsOfContinuousStates", "GetNumberOfEventIndicators", "GetNumberOfContinuousStates",
          "EnterStepMode", "GetOutputDerivatives", "DoStep", "ActivateModelPartition"})
      names.push_back(std::string("fmi3") + f);
    return names;
  }();
  static const std::vector<std::string> fmi2 = [] {
    std::vector<std::string> names;
    for (const char* f :
         {"GetTypesPlatform", "GetVersion", "SetDebugLogging", "Instantiate", "FreeInstance", "SetupExperiment",
          "EnterInitializationMode", "ExitInitializationMode", "Terminate", "Reset", "GetReal", "GetInteger",
          "GetBoolean", "GetString", "SetReal", "SetInteger", "SetBoolean", "SetString", "GetFMUstate",
          "SetFMUstate", "FreeFMUstate", "SerializedFMUstateSize", "SerializeFMUstate", "DeSerializeFMUstate",
          "GetDirectionalDerivative", "SetRealInputDerivatives", "GetRealOutputDerivatives", "DoStep", "CancelStep",
          "GetStatus", "GetRealStatus", "GetIntegerStatus", "GetBooleanStatus", "GetStringStatus"})
      names.push_back(std::string("fmi2") + f);
    return names;
  }();
  return fmiVersion == 3 ? fmi3 : fmi2;
}

}  // namespace mechsim::fmi
