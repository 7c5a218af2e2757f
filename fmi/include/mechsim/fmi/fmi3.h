/* FMI 3.0 C API: the types and function signatures that the standard documents (FMI 3.0, §2.2 and
 * §4), written for mechsim. C and C++; an FMU defines the functions, an importer takes pointers of the
 * *Function types. */
#ifndef MECHSIM_FMI_FMI3_H
#define MECHSIM_FMI_FMI3_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef void* fmi3Instance;
typedef void* fmi3InstanceEnvironment;
typedef void* fmi3FMUState;
typedef uint32_t fmi3ValueReference;
typedef float fmi3Float32;
typedef double fmi3Float64;
typedef int8_t fmi3Int8;
typedef uint8_t fmi3UInt8;
typedef int16_t fmi3Int16;
typedef uint16_t fmi3UInt16;
typedef int32_t fmi3Int32;
typedef uint32_t fmi3UInt32;
typedef int64_t fmi3Int64;
typedef uint64_t fmi3UInt64;
typedef bool fmi3Boolean;
typedef char fmi3Char;
typedef const fmi3Char* fmi3String;
typedef uint8_t fmi3Byte;
typedef const fmi3Byte* fmi3Binary;
typedef bool fmi3Clock;

typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;
typedef enum {
  fmi3Independent, fmi3Constant, fmi3Fixed, fmi3Tunable, fmi3Discrete, fmi3Dependent
} fmi3DependencyKind;
typedef enum { fmi3IntervalNotYetKnown, fmi3IntervalUnchanged, fmi3IntervalChanged } fmi3IntervalQualifier;

typedef void (*fmi3LogMessageCallback)(fmi3InstanceEnvironment instanceEnvironment, fmi3Status status,
                                       fmi3String category, fmi3String message);
typedef void (*fmi3ClockUpdateCallback)(fmi3InstanceEnvironment instanceEnvironment);
typedef void (*fmi3IntermediateUpdateCallback)(
    fmi3InstanceEnvironment instanceEnvironment, fmi3Float64 intermediateUpdateTime,
    fmi3Boolean intermediateVariableSetRequested, fmi3Boolean intermediateVariableGetAllowed,
    fmi3Boolean intermediateStepFinished, fmi3Boolean canReturnEarly, fmi3Boolean* earlyReturnRequested,
    fmi3Float64* earlyReturnTime);
typedef void (*fmi3LockPreemptionCallback)(void);
typedef void (*fmi3UnlockPreemptionCallback)(void);

/* Get/set of one variable type T with element type E (const E for set). */
#define MECHSIM_FMI3_ACCESSORS(T, E)                                                                      \
  typedef fmi3Status fmi3Get##T##Function(fmi3Instance instance, const fmi3ValueReference valueReferences[], \
                                          size_t nValueReferences, E values[], size_t nValues);             \
  typedef fmi3Status fmi3Set##T##Function(fmi3Instance instance, const fmi3ValueReference valueReferences[], \
                                          size_t nValueReferences, const E values[], size_t nValues);
MECHSIM_FMI3_ACCESSORS(Float32, fmi3Float32)
MECHSIM_FMI3_ACCESSORS(Float64, fmi3Float64)
MECHSIM_FMI3_ACCESSORS(Int8, fmi3Int8)
MECHSIM_FMI3_ACCESSORS(UInt8, fmi3UInt8)
MECHSIM_FMI3_ACCESSORS(Int16, fmi3Int16)
MECHSIM_FMI3_ACCESSORS(UInt16, fmi3UInt16)
MECHSIM_FMI3_ACCESSORS(Int32, fmi3Int32)
MECHSIM_FMI3_ACCESSORS(UInt32, fmi3UInt32)
MECHSIM_FMI3_ACCESSORS(Int64, fmi3Int64)
MECHSIM_FMI3_ACCESSORS(UInt64, fmi3UInt64)
MECHSIM_FMI3_ACCESSORS(Boolean, fmi3Boolean)
MECHSIM_FMI3_ACCESSORS(String, fmi3String)
#undef MECHSIM_FMI3_ACCESSORS

typedef const char* fmi3GetVersionFunction(void);
typedef fmi3Status fmi3SetDebugLoggingFunction(fmi3Instance instance, fmi3Boolean loggingOn, size_t nCategories,
                                               const fmi3String categories[]);
typedef fmi3Instance fmi3InstantiateModelExchangeFunction(fmi3String instanceName, fmi3String instantiationToken,
                                                          fmi3String resourcePath, fmi3Boolean visible,
                                                          fmi3Boolean loggingOn,
                                                          fmi3InstanceEnvironment instanceEnvironment,
                                                          fmi3LogMessageCallback logMessage);
typedef fmi3Instance fmi3InstantiateCoSimulationFunction(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath, fmi3Boolean visible,
    fmi3Boolean loggingOn, fmi3Boolean eventModeUsed, fmi3Boolean earlyReturnAllowed,
    const fmi3ValueReference requiredIntermediateVariables[], size_t nRequiredIntermediateVariables,
    fmi3InstanceEnvironment instanceEnvironment, fmi3LogMessageCallback logMessage,
    fmi3IntermediateUpdateCallback intermediateUpdate);
typedef fmi3Instance fmi3InstantiateScheduledExecutionFunction(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath, fmi3Boolean visible,
    fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment, fmi3LogMessageCallback logMessage,
    fmi3ClockUpdateCallback clockUpdate, fmi3LockPreemptionCallback lockPreemption,
    fmi3UnlockPreemptionCallback unlockPreemption);
typedef void fmi3FreeInstanceFunction(fmi3Instance instance);
typedef fmi3Status fmi3EnterInitializationModeFunction(fmi3Instance instance, fmi3Boolean toleranceDefined,
                                                       fmi3Float64 tolerance, fmi3Float64 startTime,
                                                       fmi3Boolean stopTimeDefined, fmi3Float64 stopTime);
typedef fmi3Status fmi3InstanceFunction(fmi3Instance instance); /* Exit...Mode, Enter...Mode, Terminate, Reset */
typedef fmi3Status fmi3GetBinaryFunction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                         size_t nValueReferences, size_t valueSizes[], fmi3Binary values[],
                                         size_t nValues);
typedef fmi3Status fmi3SetBinaryFunction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                         size_t nValueReferences, const size_t valueSizes[],
                                         const fmi3Binary values[], size_t nValues);
typedef fmi3Status fmi3GetClockFunction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                        size_t nValueReferences, fmi3Clock values[]);
typedef fmi3Status fmi3SetClockFunction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                        size_t nValueReferences, const fmi3Clock values[]);
typedef fmi3Status fmi3GetNumberOfVariableDependenciesFunction(fmi3Instance instance,
                                                               fmi3ValueReference valueReference,
                                                               size_t* nDependencies);
typedef fmi3Status fmi3GetVariableDependenciesFunction(fmi3Instance instance, fmi3ValueReference dependent,
                                                       size_t elementIndicesOfDependent[],
                                                       fmi3ValueReference independents[],
                                                       size_t elementIndicesOfIndependents[],
                                                       fmi3DependencyKind dependencyKinds[], size_t nDependencies);
typedef fmi3Status fmi3GetFMUStateFunction(fmi3Instance instance, fmi3FMUState* FMUState);
typedef fmi3Status fmi3SetFMUStateFunction(fmi3Instance instance, fmi3FMUState FMUState);
typedef fmi3Status fmi3FreeFMUStateFunction(fmi3Instance instance, fmi3FMUState* FMUState);
typedef fmi3Status fmi3SerializedFMUStateSizeFunction(fmi3Instance instance, fmi3FMUState FMUState, size_t* size);
typedef fmi3Status fmi3SerializeFMUStateFunction(fmi3Instance instance, fmi3FMUState FMUState,
                                                 fmi3Byte serializedState[], size_t size);
typedef fmi3Status fmi3DeserializeFMUStateFunction(fmi3Instance instance, const fmi3Byte serializedState[],
                                                   size_t size, fmi3FMUState* FMUState);
/* fmi3GetDirectionalDerivative and fmi3GetAdjointDerivative */
typedef fmi3Status fmi3DerivativeFunction(fmi3Instance instance, const fmi3ValueReference unknowns[],
                                          size_t nUnknowns, const fmi3ValueReference knowns[], size_t nKnowns,
                                          const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[],
                                          size_t nSensitivity);
typedef fmi3Status fmi3GetIntervalDecimalFunction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                                  size_t nValueReferences, fmi3Float64 intervals[],
                                                  fmi3IntervalQualifier qualifiers[]);
typedef fmi3Status fmi3GetIntervalFractionFunction(fmi3Instance instance,
                                                   const fmi3ValueReference valueReferences[],
                                                   size_t nValueReferences, fmi3UInt64 counters[],
                                                   fmi3UInt64 resolutions[], fmi3IntervalQualifier qualifiers[]);
typedef fmi3Status fmi3GetShiftDecimalFunction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                               size_t nValueReferences, fmi3Float64 shifts[]);
typedef fmi3Status fmi3GetShiftFractionFunction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                                size_t nValueReferences, fmi3UInt64 counters[],
                                                fmi3UInt64 resolutions[]);
typedef fmi3Status fmi3SetIntervalDecimalFunction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                                  size_t nValueReferences, const fmi3Float64 intervals[]);
typedef fmi3Status fmi3SetIntervalFractionFunction(fmi3Instance instance,
                                                   const fmi3ValueReference valueReferences[],
                                                   size_t nValueReferences, const fmi3UInt64 counters[],
                                                   const fmi3UInt64 resolutions[]);
typedef fmi3Status fmi3SetShiftDecimalFunction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                               size_t nValueReferences, const fmi3Float64 shifts[]);
typedef fmi3Status fmi3SetShiftFractionFunction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                                size_t nValueReferences, const fmi3UInt64 counters[],
                                                const fmi3UInt64 resolutions[]);
typedef fmi3Status fmi3UpdateDiscreteStatesFunction(fmi3Instance instance, fmi3Boolean* discreteStatesNeedUpdate,
                                                    fmi3Boolean* terminateSimulation,
                                                    fmi3Boolean* nominalsOfContinuousStatesChanged,
                                                    fmi3Boolean* valuesOfContinuousStatesChanged,
                                                    fmi3Boolean* nextEventTimeDefined, fmi3Float64* nextEventTime);
typedef fmi3Status fmi3CompletedIntegratorStepFunction(fmi3Instance instance,
                                                       fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                                       fmi3Boolean* enterEventMode, fmi3Boolean* terminateSimulation);
typedef fmi3Status fmi3SetTimeFunction(fmi3Instance instance, fmi3Float64 time);
typedef fmi3Status fmi3SetContinuousStatesFunction(fmi3Instance instance, const fmi3Float64 continuousStates[],
                                                   size_t nContinuousStates);
/* fmi3GetContinuousStateDerivatives, fmi3GetEventIndicators, fmi3GetContinuousStates,
 * fmi3GetNominalsOfContinuousStates */
typedef fmi3Status fmi3GetFloat64ArrayFunction(fmi3Instance instance, fmi3Float64 values[], size_t nValues);
/* fmi3GetNumberOfEventIndicators, fmi3GetNumberOfContinuousStates */
typedef fmi3Status fmi3GetCountFunction(fmi3Instance instance, size_t* count);
typedef fmi3Status fmi3GetOutputDerivativesFunction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                                    size_t nValueReferences, const fmi3Int32 orders[],
                                                    fmi3Float64 values[], size_t nValues);
typedef fmi3Status fmi3DoStepFunction(fmi3Instance instance, fmi3Float64 currentCommunicationPoint,
                                      fmi3Float64 communicationStepSize,
                                      fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                      fmi3Boolean* eventHandlingNeeded, fmi3Boolean* terminateSimulation,
                                      fmi3Boolean* earlyReturn, fmi3Float64* lastSuccessfulTime);
typedef fmi3Status fmi3ActivateModelPartitionFunction(fmi3Instance instance, fmi3ValueReference clockReference,
                                                      fmi3Float64 activationTime);

#ifdef __cplusplus
}
#endif

#endif /* MECHSIM_FMI_FMI3_H */
