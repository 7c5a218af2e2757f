/* FMI 2.0 C API (common and Co-Simulation functions): the types and function signatures that the
 * standard documents (FMI 2.0, §2.1 and §4), written for mechsim. C and C++. */
#ifndef MECHSIM_FMI_FMI2_H
#define MECHSIM_FMI_FMI2_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef void* fmi2Component;
typedef void* fmi2ComponentEnvironment;
typedef void* fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char* fmi2String;
typedef char fmi2Byte;

#define fmi2True 1
#define fmi2False 0

typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum { fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated } fmi2StatusKind;

typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment componentEnvironment, fmi2String instanceName,
                                   fmi2Status status, fmi2String category, fmi2String message, ...);
typedef void* (*fmi2CallbackAllocateMemory)(size_t nobj, size_t size);
typedef void (*fmi2CallbackFreeMemory)(void* obj);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment componentEnvironment, fmi2Status status);

typedef struct {
  fmi2CallbackLogger logger;
  fmi2CallbackAllocateMemory allocateMemory;
  fmi2CallbackFreeMemory freeMemory;
  fmi2StepFinished stepFinished;
  fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef const char* fmi2GetTypesPlatformFunction(void);
typedef const char* fmi2GetVersionFunction(void);
typedef fmi2Status fmi2SetDebugLoggingFunction(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                                               const fmi2String categories[]);
typedef fmi2Component fmi2InstantiateFunction(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                                              fmi2String fmuResourceLocation,
                                              const fmi2CallbackFunctions* functions, fmi2Boolean visible,
                                              fmi2Boolean loggingOn);
typedef void fmi2FreeInstanceFunction(fmi2Component c);
typedef fmi2Status fmi2SetupExperimentFunction(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime);
/* fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2Terminate, fmi2Reset, fmi2CancelStep */
typedef fmi2Status fmi2ComponentFunction(fmi2Component c);

#define MECHSIM_FMI2_ACCESSORS(T, E)                                                               \
  typedef fmi2Status fmi2Get##T##Function(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, \
                                          E value[]);                                               \
  typedef fmi2Status fmi2Set##T##Function(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, \
                                          const E value[]);
MECHSIM_FMI2_ACCESSORS(Real, fmi2Real)
MECHSIM_FMI2_ACCESSORS(Integer, fmi2Integer)
MECHSIM_FMI2_ACCESSORS(Boolean, fmi2Boolean)
MECHSIM_FMI2_ACCESSORS(String, fmi2String)
#undef MECHSIM_FMI2_ACCESSORS

typedef fmi2Status fmi2GetFMUstateFunction(fmi2Component c, fmi2FMUstate* FMUstate);
typedef fmi2Status fmi2SetFMUstateFunction(fmi2Component c, fmi2FMUstate FMUstate);
typedef fmi2Status fmi2FreeFMUstateFunction(fmi2Component c, fmi2FMUstate* FMUstate);
typedef fmi2Status fmi2SerializedFMUstateSizeFunction(fmi2Component c, fmi2FMUstate FMUstate, size_t* size);
typedef fmi2Status fmi2SerializeFMUstateFunction(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[],
                                                 size_t size);
typedef fmi2Status fmi2DeSerializeFMUstateFunction(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                                   fmi2FMUstate* FMUstate);
typedef fmi2Status fmi2GetDirectionalDerivativeFunction(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                                        size_t nKnown, const fmi2Real dvKnown[],
                                                        fmi2Real dvUnknown[]);
typedef fmi2Status fmi2SetRealInputDerivativesFunction(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                                       const fmi2Integer order[], const fmi2Real value[]);
typedef fmi2Status fmi2GetRealOutputDerivativesFunction(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                                        const fmi2Integer order[], fmi2Real value[]);
typedef fmi2Status fmi2DoStepFunction(fmi2Component c, fmi2Real currentCommunicationPoint,
                                      fmi2Real communicationStepSize, fmi2Boolean noSetFMUStatePriorToCurrentPoint);
typedef fmi2Status fmi2GetStatusFunction(fmi2Component c, const fmi2StatusKind s, fmi2Status* value);
typedef fmi2Status fmi2GetRealStatusFunction(fmi2Component c, const fmi2StatusKind s, fmi2Real* value);
typedef fmi2Status fmi2GetIntegerStatusFunction(fmi2Component c, const fmi2StatusKind s, fmi2Integer* value);
typedef fmi2Status fmi2GetBooleanStatusFunction(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value);
typedef fmi2Status fmi2GetStringStatusFunction(fmi2Component c, const fmi2StatusKind s, fmi2String* value);

#ifdef __cplusplus
}
#endif

#endif /* MECHSIM_FMI_FMI2_H */
