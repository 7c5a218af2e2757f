/* The FMI 2.0 Co-Simulation variant of the hand-written test FMU (lag_gain_model.h). It declares the
 * FMI types it uses itself, from the standard's documented signatures. This file has the functions
 * the FMU supports; lag_gain_unsupported2.c the rest of the common and Co-Simulation functions,
 * which log and return an error. */
#include <stddef.h>

#include "lag_gain_model.h"

#define EXPORT __attribute__((visibility("default")))
#define GUID "{a5e0c1d2-lag-gain-fmi2}"

typedef void (*Logger)(void* environment, const char* instanceName, int status, const char* category,
                       const char* message, ...);
typedef struct {
  Logger logger;
  void* (*allocateMemory)(size_t, size_t);
  void (*freeMemory)(void*);
  void (*stepFinished)(void*, int);
  void* componentEnvironment;
} Callbacks;

typedef struct {
  Model model; /* first: a Model* is the instance */
  Callbacks callbacks;
} Instance;

static void log_fmi2(void* model, int status, const char* message) {
  Instance* i = (Instance*)model;
  /* A message that is a format: "%s" keeps a '%' in it literal. */
  if (i->callbacks.logger)
    i->callbacks.logger(i->callbacks.componentEnvironment, i->model.name, status,
                        status == OK ? "logEvents" : "logStatusError", "%s", message);
}

EXPORT const char* fmi2GetVersion(void) { return "2.0"; }
EXPORT const char* fmi2GetTypesPlatform(void) { return "default"; }

EXPORT void* fmi2Instantiate(const char* instanceName, int fmuType, const char* guid, const char* resourceLocation,
                             const Callbacks* callbacks, int visible, int loggingOn) {
  Instance* i;
  (void)resourceLocation, (void)visible, (void)loggingOn;
  if (callbacks == NULL || fmuType != 1 /* fmi2CoSimulation */) return NULL;
  if (guid == NULL || strcmp(guid, GUID) != 0) {
    if (callbacks->logger)
      callbacks->logger(callbacks->componentEnvironment, instanceName, ERROR, "logStatusError",
                        "guid %s does not match %s", guid ? guid : "(null)", GUID);
    return NULL;
  }
  i = (Instance*)calloc(1, sizeof(Instance));
  if (i == NULL) return NULL;
  model_init(&i->model, instanceName, log_fmi2);
  i->callbacks = *callbacks;
  log_fmi2(i, OK, "lag_gain (FMI 2.0) instantiated");
  return i;
}

EXPORT void fmi2FreeInstance(void* instance) { free(instance); }

EXPORT int fmi2SetupExperiment(void* instance, int toleranceDefined, double tolerance, double startTime,
                               int stopTimeDefined, double stopTime) {
  Model* m = (Model*)instance;
  (void)toleranceDefined, (void)tolerance, (void)stopTimeDefined, (void)stopTime;
  if (m->s.phase != INSTANTIATED) return model_fail(m, "fmi2SetupExperiment: not instantiated");
  m->s.value[VR_TIME] = startTime;
  return OK;
}

EXPORT int fmi2EnterInitializationMode(void* instance) {
  Model* m = (Model*)instance;
  if (m->s.phase != INSTANTIATED) return model_fail(m, "fmi2EnterInitializationMode: not instantiated");
  m->s.phase = INITIALIZATION;
  return OK;
}

EXPORT int fmi2ExitInitializationMode(void* instance) {
  Model* m = (Model*)instance;
  if (m->s.phase != INITIALIZATION) return model_fail(m, "fmi2ExitInitializationMode: not in initialization mode");
  return model_exit_initialization(m);
}

EXPORT int fmi2Terminate(void* instance) { return model_terminate((Model*)instance); }

EXPORT int fmi2Reset(void* instance) {
  model_reset((Model*)instance);
  return OK;
}

/* Every message is logged whatever the categories: the importer filters. */
EXPORT int fmi2SetDebugLogging(void* instance, int loggingOn, size_t nCategories, const char* const categories[]) {
  (void)instance, (void)loggingOn, (void)nCategories, (void)categories;
  return OK;
}

EXPORT int fmi2SetReal(void* instance, const unsigned vr[], size_t nvr, const double values[]) {
  size_t k;
  for (k = 0; k < nvr; ++k)
    if (model_set((Model*)instance, vr[k], values[k]) != OK) return ERROR;
  return OK;
}

EXPORT int fmi2GetReal(void* instance, const unsigned vr[], size_t nvr, double values[]) {
  size_t k;
  for (k = 0; k < nvr; ++k)
    if (model_get((Model*)instance, vr[k], &values[k]) != OK) return ERROR;
  return OK;
}

EXPORT int fmi2GetInteger(void* instance, const unsigned vr[], size_t nvr, int values[]) {
  size_t k;
  for (k = 0; k < nvr; ++k) {
    if (vr[k] != VR_STEPS) return model_fail((Model*)instance, "fmi2GetInteger: no Integer variable with this value reference");
    values[k] = ((Model*)instance)->s.steps;
  }
  return OK;
}

EXPORT int fmi2DoStep(void* instance, double t, double h, int noSetFMUStatePriorToCurrentPoint) {
  (void)noSetFMUStatePriorToCurrentPoint;
  return model_step((Model*)instance, t, h);
}

/* fmi2Terminated (3): this FMU never asks to end the simulation. */
EXPORT int fmi2GetBooleanStatus(void* instance, int kind, int* value) {
  if (kind != 3) return model_fail((Model*)instance, "fmi2GetBooleanStatus: only fmi2Terminated is provided");
  *value = 0;
  return OK;
}

EXPORT int fmi2GetFMUstate(void* instance, void** state) {
  if (*state == NULL) *state = malloc(sizeof(ModelState));
  if (*state == NULL) return model_fail((Model*)instance, "fmi2GetFMUstate: out of memory");
  model_save((Model*)instance, (ModelState*)*state);
  return OK;
}

EXPORT int fmi2SetFMUstate(void* instance, void* state) {
  if (state == NULL) return model_fail((Model*)instance, "fmi2SetFMUstate: no state");
  model_load((Model*)instance, (const ModelState*)state);
  return OK;
}

EXPORT int fmi2FreeFMUstate(void* instance, void** state) {
  (void)instance;
  free(*state);
  *state = NULL;
  return OK;
}

EXPORT int fmi2SerializedFMUstateSize(void* instance, void* state, size_t* size) {
  (void)instance, (void)state;
  *size = sizeof(ModelState);
  return OK;
}

EXPORT int fmi2SerializeFMUstate(void* instance, void* state, char bytes[], size_t size) {
  if (size != sizeof(ModelState)) return model_fail((Model*)instance, "fmi2SerializeFMUstate: wrong size");
  memcpy(bytes, state, size);
  return OK;
}

EXPORT int fmi2DeSerializeFMUstate(void* instance, const char bytes[], size_t size, void** state) {
  if (size != sizeof(ModelState)) return model_fail((Model*)instance, "fmi2DeSerializeFMUstate: wrong size");
  *state = malloc(size);
  if (*state == NULL) return model_fail((Model*)instance, "fmi2DeSerializeFMUstate: out of memory");
  memcpy(*state, bytes, size);
  return OK;
}

/* For lag_gain_unsupported2.c: logs that `function` is not supported, returns an error. */
int lag_gain_unsupported(void* instance, const char* function) {
  char text[160];
  snprintf(text, sizeof text, "%s: not supported by this FMU (Real variables and one Integer output)", function);
  return model_fail((Model*)instance, text);
}
