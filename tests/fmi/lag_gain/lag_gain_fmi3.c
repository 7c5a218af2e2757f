/* The FMI 3.0 Co-Simulation variant of the hand-written test FMU (lag_gain_model.h). It declares the
 * FMI types it uses itself, from the standard's documented signatures. This file has the functions
 * the FMU supports; lag_gain_unsupported3.c the rest of the standard's list, which log and return
 * an error. */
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
  if ((token == NULL || strcmp(token, TOKEN) != 0) && !LAG_GAIN_HAS_FAULT(ANY_TOKEN)) {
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
  if (m->s.phase != INSTANTIATED) return model_fail(m, "fmi3EnterInitializationMode: not instantiated");
  m->s.value[VR_TIME] = startTime;
  m->s.phase = INITIALIZATION;
  return OK;
}

EXPORT int fmi3ExitInitializationMode(void* instance) {
  Model* m = (Model*)instance;
  if (m->s.phase != INITIALIZATION) return model_fail(m, "fmi3ExitInitializationMode: not in initialization mode");
  return model_exit_initialization(m);
}

EXPORT int fmi3Terminate(void* instance) { return model_terminate((Model*)instance); }

EXPORT int fmi3Reset(void* instance) {
  model_reset((Model*)instance);
  return OK;
}

/* Every message is logged whatever the categories: the importer filters. */
EXPORT int fmi3SetDebugLogging(void* instance, bool loggingOn, size_t nCategories, const char* const categories[]) {
  (void)instance, (void)loggingOn, (void)nCategories, (void)categories;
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
    values[k] = ((Model*)instance)->s.steps;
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
  *lastSuccessfulTime = m->s.value[VR_TIME];
  return status;
}

EXPORT int fmi3GetFMUState(void* instance, void** state) {
  if (*state == NULL) *state = malloc(sizeof(ModelState));
  if (*state == NULL) return model_fail((Model*)instance, "fmi3GetFMUState: out of memory");
  model_save((Model*)instance, (ModelState*)*state);
  return OK;
}

EXPORT int fmi3SetFMUState(void* instance, void* state) {
  if (state == NULL) return model_fail((Model*)instance, "fmi3SetFMUState: no state");
  model_load((Model*)instance, (const ModelState*)state);
  return OK;
}

EXPORT int fmi3FreeFMUState(void* instance, void** state) {
  (void)instance;
  free(*state);
  *state = NULL;
  return OK;
}

EXPORT int fmi3SerializedFMUStateSize(void* instance, void* state, size_t* size) {
  (void)instance, (void)state;
  *size = sizeof(ModelState);
  return OK;
}

EXPORT int fmi3SerializeFMUState(void* instance, void* state, unsigned char bytes[], size_t size) {
  if (size != sizeof(ModelState)) return model_fail((Model*)instance, "fmi3SerializeFMUState: wrong size");
  memcpy(bytes, state, size);
  return OK;
}

EXPORT int fmi3DeserializeFMUState(void* instance, const unsigned char bytes[], size_t size, void** state) {
  if (size != sizeof(ModelState)) return model_fail((Model*)instance, "fmi3DeserializeFMUState: wrong size");
  *state = malloc(size);
  if (*state == NULL) return model_fail((Model*)instance, "fmi3DeserializeFMUState: out of memory");
  memcpy(*state, bytes, size);
  return OK;
}

/* For lag_gain_unsupported3.c: logs that `function` is not supported, returns an error. */
int lag_gain_unsupported(void* instance, const char* function) {
  char text[160];
  snprintf(text, sizeof text, "%s: not supported by this FMU (Co-Simulation, Float64 and one Int32 output)", function);
  return model_fail((Model*)instance, text);
}
