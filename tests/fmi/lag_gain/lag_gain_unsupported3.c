/* The FMI 3.0 functions the hand-written test FMU does not support (Model Exchange, Scheduled
 * Execution, event mode, clocks, other types, derivatives, configuration mode): FMI 3.0 requires
 * every function of its list to be exported, so each is here, logs that it is not supported and
 * returns an error. Get/set of an empty list succeed: there is nothing to get or set. Parameters are
 * unused on purpose (built with -Wno-unused-parameter); pointer types are written as void*. */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "lag_gain_faults.h"

#define EXPORT __attribute__((visibility("default")))
#define UNSUPPORTED(name) return lag_gain_unsupported(instance, #name)

typedef void (*LogMessage)(void* environment, int status, const char* category, const char* message);

int lag_gain_unsupported(void* instance, const char* function);

EXPORT void* fmi3InstantiateModelExchange(const char* name, const char* token, const char* resources, bool visible,
                                          bool loggingOn, void* environment, LogMessage logMessage) {
  if (logMessage) logMessage(environment, 3, "logStatusError", "fmi3InstantiateModelExchange: Co-Simulation only");
  return NULL;
}
EXPORT void* fmi3InstantiateScheduledExecution(const char* name, const char* token, const char* resources, bool visible,
                                               bool loggingOn, void* environment, LogMessage logMessage,
                                               void* clockUpdate, void* lockPreemption, void* unlockPreemption) {
  if (logMessage) logMessage(environment, 3, "logStatusError", "fmi3InstantiateScheduledExecution: Co-Simulation only");
  return NULL;
}

/* Get and set of the types this FMU has no variables of (and set of its Int32 output). */
#define GET_SET(T)                                                                                   \
  EXPORT int fmi3Get##T(void* instance, const uint32_t vr[], size_t nvr, void* values, size_t nValues) { \
    if (nvr == 0) return 0;                                                                          \
    UNSUPPORTED(fmi3Get##T);                                                                         \
  }                                                                                                  \
  EXPORT int fmi3Set##T(void* instance, const uint32_t vr[], size_t nvr, const void* values, size_t nValues) { \
    if (nvr == 0) return 0;                                                                          \
    UNSUPPORTED(fmi3Set##T);                                                                         \
  }
GET_SET(Float32)
GET_SET(Int8)
GET_SET(UInt8)
GET_SET(Int16)
GET_SET(UInt16)
GET_SET(UInt32)
GET_SET(Int64)
GET_SET(UInt64)
GET_SET(Boolean)
GET_SET(String)
EXPORT int fmi3SetInt32(void* instance, const uint32_t vr[], size_t nvr, const int32_t values[], size_t nValues) {
  if (nvr == 0) return 0;
  UNSUPPORTED(fmi3SetInt32 of an output);
}
EXPORT int fmi3GetBinary(void* instance, const uint32_t vr[], size_t nvr, size_t sizes[], void* values, size_t n) {
  if (nvr == 0) return 0;
  UNSUPPORTED(fmi3GetBinary);
}
EXPORT int fmi3SetBinary(void* instance, const uint32_t vr[], size_t nvr, const size_t sizes[], const void* values,
                         size_t n) {
  if (nvr == 0) return 0;
  UNSUPPORTED(fmi3SetBinary);
}
EXPORT int fmi3GetClock(void* instance, const uint32_t vr[], size_t nvr, bool values[]) { UNSUPPORTED(fmi3GetClock); }
EXPORT int fmi3SetClock(void* instance, const uint32_t vr[], size_t nvr, const bool values[]) { UNSUPPORTED(fmi3SetClock); }

EXPORT int fmi3EnterEventMode(void* instance) { UNSUPPORTED(fmi3EnterEventMode); }
EXPORT int fmi3EnterStepMode(void* instance) { UNSUPPORTED(fmi3EnterStepMode); }
EXPORT int fmi3EnterConfigurationMode(void* instance) { UNSUPPORTED(fmi3EnterConfigurationMode); }
EXPORT int fmi3ExitConfigurationMode(void* instance) { UNSUPPORTED(fmi3ExitConfigurationMode); }
EXPORT int fmi3EvaluateDiscreteStates(void* instance) { UNSUPPORTED(fmi3EvaluateDiscreteStates); }
EXPORT int fmi3EnterContinuousTimeMode(void* instance) { UNSUPPORTED(fmi3EnterContinuousTimeMode); }

EXPORT int fmi3GetNumberOfVariableDependencies(void* instance, uint32_t vr, size_t* n) {
  UNSUPPORTED(fmi3GetNumberOfVariableDependencies);
}
EXPORT int fmi3GetVariableDependencies(void* instance, uint32_t dependent, size_t elementIndicesOfDependent[],
                                       uint32_t independents[], size_t elementIndicesOfIndependents[], void* kinds,
                                       size_t n) {
  UNSUPPORTED(fmi3GetVariableDependencies);
}
EXPORT int fmi3GetDirectionalDerivative(void* instance, const uint32_t unknowns[], size_t nUnknowns,
                                        const uint32_t knowns[], size_t nKnowns, const double seed[], size_t nSeed,
                                        double sensitivity[], size_t nSensitivity) {
  UNSUPPORTED(fmi3GetDirectionalDerivative);
}
#if !LAG_GAIN_HAS_FAULT(MISSING_FUNCTION)
EXPORT int fmi3GetAdjointDerivative(void* instance, const uint32_t unknowns[], size_t nUnknowns,
                                    const uint32_t knowns[], size_t nKnowns, const double seed[], size_t nSeed,
                                    double sensitivity[], size_t nSensitivity) {
  UNSUPPORTED(fmi3GetAdjointDerivative);
}
#endif
EXPORT int fmi3GetOutputDerivatives(void* instance, const uint32_t vr[], size_t nvr, const int32_t orders[],
                                    double values[], size_t nValues) {
  UNSUPPORTED(fmi3GetOutputDerivatives);
}

EXPORT int fmi3GetIntervalDecimal(void* instance, const uint32_t vr[], size_t nvr, double intervals[], void* qualifiers) {
  UNSUPPORTED(fmi3GetIntervalDecimal);
}
EXPORT int fmi3GetIntervalFraction(void* instance, const uint32_t vr[], size_t nvr, uint64_t counters[],
                                   uint64_t resolutions[], void* qualifiers) {
  UNSUPPORTED(fmi3GetIntervalFraction);
}
EXPORT int fmi3GetShiftDecimal(void* instance, const uint32_t vr[], size_t nvr, double shifts[]) {
  UNSUPPORTED(fmi3GetShiftDecimal);
}
EXPORT int fmi3GetShiftFraction(void* instance, const uint32_t vr[], size_t nvr, uint64_t counters[],
                                uint64_t resolutions[]) {
  UNSUPPORTED(fmi3GetShiftFraction);
}
EXPORT int fmi3SetIntervalDecimal(void* instance, const uint32_t vr[], size_t nvr, const double intervals[]) {
  UNSUPPORTED(fmi3SetIntervalDecimal);
}
EXPORT int fmi3SetIntervalFraction(void* instance, const uint32_t vr[], size_t nvr, const uint64_t counters[],
                                   const uint64_t resolutions[]) {
  UNSUPPORTED(fmi3SetIntervalFraction);
}
EXPORT int fmi3SetShiftDecimal(void* instance, const uint32_t vr[], size_t nvr, const double shifts[]) {
  UNSUPPORTED(fmi3SetShiftDecimal);
}
EXPORT int fmi3SetShiftFraction(void* instance, const uint32_t vr[], size_t nvr, const uint64_t counters[],
                                const uint64_t resolutions[]) {
  UNSUPPORTED(fmi3SetShiftFraction);
}

EXPORT int fmi3UpdateDiscreteStates(void* instance, bool* needUpdate, bool* terminate, bool* nominalsChanged,
                                    bool* valuesChanged, bool* nextEventTimeDefined, double* nextEventTime) {
  UNSUPPORTED(fmi3UpdateDiscreteStates);
}
EXPORT int fmi3CompletedIntegratorStep(void* instance, bool noSetFMUStatePriorToCurrentPoint, bool* enterEventMode,
                                       bool* terminateSimulation) {
  UNSUPPORTED(fmi3CompletedIntegratorStep);
}
EXPORT int fmi3SetTime(void* instance, double time) { UNSUPPORTED(fmi3SetTime); }
EXPORT int fmi3SetContinuousStates(void* instance, const double x[], size_t n) { UNSUPPORTED(fmi3SetContinuousStates); }
EXPORT int fmi3GetContinuousStateDerivatives(void* instance, double d[], size_t n) {
  UNSUPPORTED(fmi3GetContinuousStateDerivatives);
}
EXPORT int fmi3GetEventIndicators(void* instance, double z[], size_t n) { UNSUPPORTED(fmi3GetEventIndicators); }
EXPORT int fmi3GetContinuousStates(void* instance, double x[], size_t n) { UNSUPPORTED(fmi3GetContinuousStates); }
EXPORT int fmi3GetNominalsOfContinuousStates(void* instance, double x[], size_t n) {
  UNSUPPORTED(fmi3GetNominalsOfContinuousStates);
}
EXPORT int fmi3GetNumberOfEventIndicators(void* instance, size_t* n) { UNSUPPORTED(fmi3GetNumberOfEventIndicators); }
EXPORT int fmi3GetNumberOfContinuousStates(void* instance, size_t* n) { UNSUPPORTED(fmi3GetNumberOfContinuousStates); }
EXPORT int fmi3ActivateModelPartition(void* instance, uint32_t clock, double activationTime) {
  UNSUPPORTED(fmi3ActivateModelPartition);
}
