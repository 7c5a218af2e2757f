/* The FMI 3.0 Co-Simulation variant of the hand-written test FMU (lag_gain_model.h). It declares the
 * FMI types it uses itself, from the standard's documented signatures, and exports the functions a
 * Co-Simulation importer calls plus fmi3GetInt32 (a complete FMU exports the whole list). */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "lag_gain_model.h"

#define EXPORT __attribute__((visibility("default")))
#define TOKEN "{a5e0c1d2-lag-gain-fmi3}"

typedef void (*LogMessage)(void* environment, int status, const char* category, const char* message);

typedef struct {
  Model model; /* first: a Model* is the instance */
  void* environment;
  LogMessage logMessage;
} Instance;

static void log_fmi3(void* model, int status, const char* message) {
  Instance* i = (Instance*)model;
  if (i->logMessage) i->logMessage(i->environment, status, status == OK ? "logEvents" : "logStatusError", message);
}

EXPORT const char* fmi3GetVersion(void) { return "3.0"; }

EXPORT void* fmi3InstantiateCoSimulation(const char* instanceName, const char* token, const char* resourcePath,
                                         bool visible, bool loggingOn, bool eventModeUsed, bool earlyReturnAllowed,
                                         const uint32_t required[], size_t nRequired, void* environment,
                                         LogMessage logMessage, void* intermediateUpdate) {
  Instance* i;
  (void)resourcePath, (void)visible, (void)loggingOn, (void)earlyReturnAllowed, (void)required, (void)intermediateUpdate;
  if (token == NULL || strcmp(token, TOKEN) != 0) {
    if (logMessage) logMessage(environment, ERROR, "logStatusError", "instantiationToken does not match " TOKEN);
    return NULL;
  }
  if (eventModeUsed || nRequired > 0) return NULL;
  i = (Instance*)calloc(1, sizeof(Instance));
  if (i == NULL) return NULL;
  model_init(&i->model, instanceName, log_fmi3);
  i->environment = environment;
  i->logMessage = logMessage;
  log_fmi3(i, OK, "lag_gain (FMI 3.0) instantiated");
  return i;
}

EXPORT void fmi3FreeInstance(void* instance) { free(instance); }

EXPORT int fmi3EnterInitializationMode(void* instance, bool toleranceDefined, double tolerance, double startTime,
                                       bool stopTimeDefined, double stopTime) {
  Model* m = (Model*)instance;
  (void)toleranceDefined, (void)tolerance, (void)stopTimeDefined, (void)stopTime;
  if (m->phase != INSTANTIATED) return model_fail(m, "fmi3EnterInitializationMode: not instantiated");
  m->value[VR_TIME] = startTime;
  m->phase = INITIALIZATION;
  return OK;
}

EXPORT int fmi3ExitInitializationMode(void* instance) {
  Model* m = (Model*)instance;
  if (m->phase != INITIALIZATION) return model_fail(m, "fmi3ExitInitializationMode: not in initialization mode");
  return model_exit_initialization(m);
}

EXPORT int fmi3Terminate(void* instance) {
  ((Model*)instance)->phase = TERMINATED;
  return OK;
}

EXPORT int fmi3SetFloat64(void* instance, const uint32_t vr[], size_t nvr, const double values[], size_t nValues) {
  size_t k;
  if (nvr != nValues) return model_fail((Model*)instance, "fmi3SetFloat64: nValues != nValueReferences");
  for (k = 0; k < nvr; ++k)
    if (model_set((Model*)instance, vr[k], values[k]) != OK) return ERROR;
  return OK;
}

EXPORT int fmi3GetFloat64(void* instance, const uint32_t vr[], size_t nvr, double values[], size_t nValues) {
  size_t k;
  if (nvr != nValues) return model_fail((Model*)instance, "fmi3GetFloat64: nValues != nValueReferences");
  for (k = 0; k < nvr; ++k)
    if (model_get((Model*)instance, vr[k], &values[k]) != OK) return ERROR;
  return OK;
}

EXPORT int fmi3GetInt32(void* instance, const uint32_t vr[], size_t nvr, int32_t values[], size_t nValues) {
  size_t k;
  for (k = 0; k < nvr && k < nValues; ++k) {
    if (vr[k] != VR_STEPS) return model_fail((Model*)instance, "fmi3GetInt32: no Int32 variable with this value reference");
    values[k] = ((Model*)instance)->steps;
  }
  return OK;
}

EXPORT int fmi3DoStep(void* instance, double t, double h, bool noSetFMUStatePriorToCurrentPoint,
                      bool* eventHandlingNeeded, bool* terminateSimulation, bool* earlyReturn,
                      double* lastSuccessfulTime) {
  Model* m = (Model*)instance;
  int status;
  (void)noSetFMUStatePriorToCurrentPoint;
  *eventHandlingNeeded = false;
  *terminateSimulation = false;
  *earlyReturn = false;
  status = model_step(m, t, h);
  *lastSuccessfulTime = m->value[VR_TIME];
  return status;
}
