/* The FMI 2.0 Co-Simulation variant of the hand-written test FMU (lag_gain_model.h). It declares the
 * FMI types it uses itself, from the standard's documented signatures, and exports the functions a
 * Co-Simulation importer calls, fmi2GetBooleanStatus among them, plus fmi2GetInteger (a complete FMU
 * exports the whole list). */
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
  if (m->phase != INSTANTIATED) return model_fail(m, "fmi2SetupExperiment: not instantiated");
  m->value[VR_TIME] = startTime;
  return OK;
}

EXPORT int fmi2EnterInitializationMode(void* instance) {
  Model* m = (Model*)instance;
  if (m->phase != INSTANTIATED) return model_fail(m, "fmi2EnterInitializationMode: not instantiated");
  m->phase = INITIALIZATION;
  return OK;
}

EXPORT int fmi2ExitInitializationMode(void* instance) {
  Model* m = (Model*)instance;
  if (m->phase != INITIALIZATION) return model_fail(m, "fmi2ExitInitializationMode: not in initialization mode");
  return model_exit_initialization(m);
}

EXPORT int fmi2Terminate(void* instance) {
  ((Model*)instance)->phase = TERMINATED;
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
    values[k] = ((Model*)instance)->steps;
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
