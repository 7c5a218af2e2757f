/* An independent FMI importer in plain C (no mechsim header): it dlopens an unzipped FMU's binary and
 * drives it through the FMI 3.0 or 2.0 Co-Simulation call sequence. It declares the few FMI types it
 * needs itself, from the standard's documented signatures. fmi_export_test.cpp exports the FMUs,
 * unzips them, reads value references and tokens from modelDescription.xml and runs this program.
 *
 *   fmi_driver pd VERSION DIR TOKEN kd x_d1 v_d1 a_d1 x1 v1 a_cmd1 a_cmd2 time
 *       controller.pd2 exported with --set kp=4: parameters, feedthrough, FMU state, refusals
 *   fmi_driver quintic VERSION DIR TOKEN end.x duration position.x time
 *       trajectory.quintic: closed-form values, FMU state serialized, restored and stepped again
 *   fmi_driver run VERSION DIR TOKEN STEPS H vr...
 *       STEPS steps of H from t = 0 with start values; prints the values of vr... after each step (%a)
 *       and the folder every mapped library comes from (for the self-containment check)
 * Exit 0 when every check holds; each failed check prints one line naming it. */
#include <dirent.h>
#include <dlfcn.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdarg.h>

/* FMI 3.0 (fmi3FunctionTypes.h in the standard) and FMI 2.0 types used here. */
typedef void* Instance;
typedef int Status; /* ok 0, warning 1, discard 2, error 3, fatal 4 in both versions */
typedef void (*Log3)(void* env, int status, const char* category, const char* message);
typedef Instance (*Instantiate3)(const char*, const char*, const char*, bool, bool, bool, bool, const uint32_t*,
                                 size_t, void*, Log3, void*);
typedef int (*Status3)(Instance);
typedef int (*EnterInit3)(Instance, bool, double, double, bool, double);
typedef int (*Values3)(Instance, const uint32_t*, size_t, double*, size_t);
typedef int (*DoStep3)(Instance, double, double, bool, bool*, bool*, bool*, double*);
typedef int (*GetClock3)(Instance, const uint32_t*, size_t, bool*);

typedef void (*Log2)(void* env, const char* instance, int status, const char* category, const char* message, ...);
typedef struct {
  Log2 logger;
  void* (*allocateMemory)(size_t, size_t);
  void (*freeMemory)(void*);
  void (*stepFinished)(void*, int);
  void* componentEnvironment;
} Callbacks2;
typedef Instance (*Instantiate2)(const char*, int, const char*, const char*, const Callbacks2*, int, int);
typedef int (*Setup2)(Instance, int, double, double, int, double);
typedef int (*Status2)(Instance);
typedef int (*Values2)(Instance, const unsigned*, size_t, double*);
typedef int (*DoStep2)(Instance, double, double, int);
typedef int (*GetStatusKind2)(Instance, int, int*);

typedef int (*GetState)(Instance, void**);
typedef int (*SetState)(Instance, void*);
typedef int (*FreeState)(Instance, void**);
typedef int (*StateSize)(Instance, void*, size_t*);
typedef int (*Serialize)(Instance, void*, unsigned char*, size_t);
typedef int (*Deserialize)(Instance, const unsigned char*, size_t, void**);

static int failures = 0;
static char lastLog[4096];

static void check(bool ok, const char* what) {
  if (!ok) {
    printf("FAILED: %s\n", what);
    ++failures;
  }
}

static void logger3(void* env, int status, const char* category, const char* message) {
  (void)env;
  snprintf(lastLog, sizeof lastLog, "[%d %s] %s", status, category, message);
  fprintf(stderr, "fmu log: %s\n", lastLog);
}

static void logger2(void* env, const char* instance, int status, const char* category, const char* format, ...) {
  char message[3000];
  va_list args;
  va_start(args, format);
  vsnprintf(message, sizeof message, format, args);
  va_end(args);
  (void)env;
  snprintf(lastLog, sizeof lastLog, "[%d %s %s] %s", status, category, instance, message);
  fprintf(stderr, "fmu log: %s\n", lastLog);
}

/* One FMU instance behind the calls both versions share. */
typedef struct {
  int version;
  void* library;
  Instance instance;
  Status3 exitInit3, terminate3;
  EnterInit3 enterInit3;
  Values3 get3, set3;
  DoStep3 doStep3;
  Setup2 setup2;
  Status2 enterInit2, exitInit2, terminate2;
  Values2 get2, set2;
  DoStep2 doStep2;
  GetState getState;
  SetState setState;
  FreeState freeState;
  StateSize stateSize;
  Serialize serialize;
  Deserialize deserialize;
  void (*freeInstance)(Instance);
} Fmu;

static void* symbol(Fmu* f, const char* name3, const char* name2) {
  const char* name = f->version == 3 ? name3 : name2;
  void* s = dlsym(f->library, name);
  if (s == NULL) {
    printf("FAILED: no exported function %s\n", name);
    exit(1);
  }
  return s;
}

static Callbacks2 callbacks2 = {logger2, calloc, free, NULL, NULL};

/* Opens DIR/binaries/<platform>/<id>.so. */
static void openFmu(Fmu* f, int version, const char* dir) {
  char folder[2048], path[4096] = "";
  memset(f, 0, sizeof *f);
  f->version = version;
  /* binaries/<platform>/ holds one file, <modelIdentifier>.so */
  snprintf(folder, sizeof folder, "%s/binaries/%s", dir, version == 3 ? "x86_64-linux" : "linux64");
  DIR* d = opendir(folder);
  for (struct dirent* e = d ? readdir(d) : NULL; e != NULL; e = readdir(d))
    if (strstr(e->d_name, ".so") != NULL) snprintf(path, sizeof path, "%s/%s", folder, e->d_name);
  if (d) closedir(d);
  if (path[0] == '\0') {
    printf("FAILED: no binary in %s\n", folder);
    exit(1);
  }
  f->library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (f->library == NULL) {
    printf("FAILED: dlopen %s: %s\n", path, dlerror());
    exit(1);
  }
  f->getState = (GetState)symbol(f, "fmi3GetFMUState", "fmi2GetFMUstate");
  f->setState = (SetState)symbol(f, "fmi3SetFMUState", "fmi2SetFMUstate");
  f->freeState = (FreeState)symbol(f, "fmi3FreeFMUState", "fmi2FreeFMUstate");
  f->stateSize = (StateSize)symbol(f, "fmi3SerializedFMUStateSize", "fmi2SerializedFMUstateSize");
  f->serialize = (Serialize)symbol(f, "fmi3SerializeFMUState", "fmi2SerializeFMUstate");
  f->deserialize = (Deserialize)symbol(f, "fmi3DeserializeFMUState", "fmi2DeSerializeFMUstate");
  f->freeInstance = (void (*)(Instance))symbol(f, "fmi3FreeInstance", "fmi2FreeInstance");
  if (version == 3) {
    f->enterInit3 = (EnterInit3)symbol(f, "fmi3EnterInitializationMode", "");
    f->exitInit3 = (Status3)symbol(f, "fmi3ExitInitializationMode", "");
    f->terminate3 = (Status3)symbol(f, "fmi3Terminate", "");
    f->get3 = (Values3)symbol(f, "fmi3GetFloat64", "");
    f->set3 = (Values3)symbol(f, "fmi3SetFloat64", "");
    f->doStep3 = (DoStep3)symbol(f, "fmi3DoStep", "");
  } else {
    f->setup2 = (Setup2)symbol(f, "", "fmi2SetupExperiment");
    f->enterInit2 = (Status2)symbol(f, "", "fmi2EnterInitializationMode");
    f->exitInit2 = (Status2)symbol(f, "", "fmi2ExitInitializationMode");
    f->terminate2 = (Status2)symbol(f, "", "fmi2Terminate");
    f->get2 = (Values2)symbol(f, "", "fmi2GetReal");
    f->set2 = (Values2)symbol(f, "", "fmi2SetReal");
    f->doStep2 = (DoStep2)symbol(f, "", "fmi2DoStep");
  }
}

static Instance instantiate(Fmu* f, const char* dir, const char* token) {
  char resources[4096];
  if (f->version == 3) {
    snprintf(resources, sizeof resources, "%s/resources/", dir);
    Instantiate3 inst = (Instantiate3)symbol(f, "fmi3InstantiateCoSimulation", "");
    return inst("driver", token, resources, false, true, false, false, NULL, 0, NULL, logger3, NULL);
  }
  snprintf(resources, sizeof resources, "file://%s/resources", dir);
  Instantiate2 inst = (Instantiate2)symbol(f, "", "fmi2Instantiate");
  return inst("driver", 1 /* fmi2CoSimulation */, token, resources, &callbacks2, 0, 1);
}

static Status set(Fmu* f, uint32_t vr, double value) {
  unsigned vr2 = vr;
  return f->version == 3 ? f->set3(f->instance, &vr, 1, &value, 1) : f->set2(f->instance, &vr2, 1, &value);
}

static double get(Fmu* f, uint32_t vr) {
  double value = -1e300;
  unsigned vr2 = vr;
  const Status s = f->version == 3 ? f->get3(f->instance, &vr, 1, &value, 1) : f->get2(f->instance, &vr2, 1, &value);
  check(s == 0, "get returns ok");
  return value;
}

static Status initialize(Fmu* f, double stop) {
  Status s;
  if (f->version == 3) {
    s = f->enterInit3(f->instance, true, 1e-8, 0.0, true, stop);
    return s != 0 ? s : f->exitInit3(f->instance);
  }
  s = f->setup2(f->instance, 1, 1e-8, 0.0, 1, stop);
  if (s == 0) s = f->enterInit2(f->instance);
  return s != 0 ? s : f->exitInit2(f->instance);
}

static Status step(Fmu* f, double t, double h) {
  if (f->version == 3) {
    bool event = true, terminate = true, early = true;
    double last = -1;
    const Status s = f->doStep3(f->instance, t, h, false, &event, &terminate, &early, &last);
    check(!event && !terminate && !early, "fmi3DoStep asks for no event, termination or early return");
    if (s == 0) check(last == t + h, "fmi3DoStep lastSuccessfulTime = t + h");
    return s;
  }
  return f->doStep2(f->instance, t, h, 0);
}

/* Serialize `state`, free it and deserialize a copy: the round trip an importer makes to disk. */
static void* throughBytes(Fmu* f, void* state) {
  size_t size = 0;
  check(f->stateSize(f->instance, state, &size) == 0 && size > 0, "serialized state size");
  unsigned char* bytes = malloc(size);
  check(f->serialize(f->instance, state, bytes, size) == 0, "serialize FMU state");
  check(f->freeState(f->instance, &state) == 0 && state == NULL, "free FMU state");
  void* copy = NULL;
  check(f->deserialize(f->instance, bytes, size, &copy) == 0 && copy != NULL, "deserialize FMU state");
  check(f->deserialize(f->instance, bytes, size - 1, &state) == 3, "a truncated state is refused");
  free(bytes);
  return copy;
}

static void finish(Fmu* f) {
  check((f->version == 3 ? f->terminate3(f->instance) : f->terminate2(f->instance)) == 0, "terminate");
  f->freeInstance(f->instance);
  dlclose(f->library);
}

static int pd(Fmu* f, const char* dir, const char* token, char** vr) {
  const uint32_t kd = atoi(vr[0]), xd = atoi(vr[1]), vd = atoi(vr[2]), ad = atoi(vr[3]), x = atoi(vr[4]),
                 v = atoi(vr[5]), cmd1 = atoi(vr[6]), cmd2 = atoi(vr[7]), time = atoi(vr[8]);
  check(instantiate(f, dir, "{not-the-token}") == NULL, "a wrong instantiation token is refused");
  check(strstr(lastLog, "does not match") != NULL, "the token refusal is logged");
  f->instance = instantiate(f, dir, token);
  if (f->instance == NULL) {
    printf("FAILED: instantiate\n");
    return 1;
  }
  check(step(f, 0.0, 0.01) == 3 && strstr(lastLog, "not allowed in state 'instantiated'") != NULL,
        "doStep before initialization is refused and logged with the state");
  check(set(f, kd, 2.0) == 0, "set parameter kd");
  check(initialize(f, 1.0) == 0, "initialize");
  check(set(f, xd, 1.5) == 0 && set(f, vd, 0.5) == 0 && set(f, ad, 0.25) == 0 && set(f, x, 1.0) == 0 &&
            set(f, v, 0.1) == 0,
        "set inputs");
  /* a_cmd = a_d + kd (v_d - v) + kp (x_d - x) with kp = 4 from export-fmu --set: 0.25 + 0.8 + 2 */
  check(get(f, cmd1) == 0.25 + 2.0 * (0.5 - 0.1) + 4.0 * (1.5 - 1.0), "a_cmd[1] closed form");
  check(get(f, cmd2) == 0.0, "a_cmd[2] of the untouched channel is 0");
  check(step(f, 0.0, 0.01) == 0, "doStep");
  check(get(f, time) == 0.01, "time after one step");
  void* saved = NULL;
  check(f->getState(f->instance, &saved) == 0 && saved != NULL, "get FMU state");
  check(set(f, x, 0.0) == 0, "set input x");
  check(get(f, cmd1) == 0.25 + 0.8 + 6.0, "a_cmd[1] follows the new input");
  saved = throughBytes(f, saved);
  check(f->setState(f->instance, saved) == 0, "set FMU state");
  check(get(f, cmd1) == 0.25 + 2.0 * (0.5 - 0.1) + 4.0 * (1.5 - 1.0), "a_cmd[1] restored with the inputs");
  check(get(f, time) == 0.01, "time restored");
  check(set(f, kd, 1.0) == 3 && strstr(lastLog, "fixed after initialization") != NULL,
        "a fixed parameter is refused after initialization, with the component's message");
  /* The refused set was an error: only restoring a state, reset or free may follow. */
  check(step(f, 0.01, 0.01) == 3 && strstr(lastLog, "not allowed in state 'error'") != NULL,
        "doStep in the error state is refused");
  check(f->setState(f->instance, saved) == 0, "an FMU state brings the instance back from the error state");
  check(step(f, 0.01, 0.01) == 0, "doStep after the restore");
  check(f->freeState(f->instance, &saved) == 0, "free FMU state");
  if (f->version == 3) {
    GetClock3 getClock = (GetClock3)symbol(f, "fmi3GetClock", "");
    check(getClock(f->instance, &time, 1, NULL) == 3 && strstr(lastLog, "not supported") != NULL,
          "fmi3GetClock is refused with a reason");
    check(f->enterInit3(f->instance, false, 0, 0, false, 0) == 3 && strstr(lastLog, "step mode") != NULL,
          "fmi3EnterInitializationMode in step mode is refused");
  } else {
    GetStatusKind2 getStatus = (GetStatusKind2)symbol(f, "", "fmi2GetStatus");
    int last = -1;
    check(getStatus(f->instance, 0 /* fmi2DoStepStatus */, &last) == 0 && last == 0, "fmi2GetStatus of the last step");
    Status2 cancel = (Status2)symbol(f, "", "fmi2CancelStep");
    check(cancel(f->instance) == 3 && strstr(lastLog, "not supported") != NULL, "fmi2CancelStep is refused with a reason");
    check(f->enterInit2(f->instance) == 3 && strstr(lastLog, "step mode") != NULL,
          "fmi2EnterInitializationMode in step mode is refused");
  }
  finish(f);
  return failures != 0;
}

/* Quintic blend s(u) = 10u^3 - 15u^4 + 6u^5 from 0 to end.x over `duration`. */
static double quintic(double u) { return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u); }

static int trajectory(Fmu* f, const char* dir, const char* token, char** vr) {
  const uint32_t endX = atoi(vr[0]), duration = atoi(vr[1]), positionX = atoi(vr[2]), time = atoi(vr[3]);
  f->instance = instantiate(f, dir, token);
  if (f->instance == NULL) {
    printf("FAILED: instantiate\n");
    return 1;
  }
  check(set(f, endX, 2.0) == 0 && set(f, duration, 1.0) == 0, "set parameters");
  check(initialize(f, 1.0) == 0, "initialize");
  const double h = 0.125; /* binary fractions: t is exact, so the closed form is compared to 1e-15 */
  double t = 0.0;
  for (int k = 0; k < 2; ++k, t += h) check(step(f, t, h) == 0, "doStep to t = 0.25");
  void* saved = NULL;
  check(f->getState(f->instance, &saved) == 0, "get FMU state at t = 0.25");
  for (int k = 0; k < 2; ++k, t += h) check(step(f, t, h) == 0, "doStep to t = 0.5");
  const double atHalf = get(f, positionX);
  /* Tolerance 1e-15: a few roundings of a degree-5 polynomial of values <= 2. */
  check(atHalf > 1.0 - 1e-15 && atHalf < 1.0 + 1e-15, "position.x(0.5) = 2 s(0.5) = 1");
  saved = throughBytes(f, saved);
  check(f->setState(f->instance, saved) == 0, "restore the state of t = 0.25");
  check(get(f, time) == 0.25, "time is 0.25 again");
  const double atQuarter = get(f, positionX);
  check(atQuarter > 2.0 * quintic(0.25) - 1e-15 && atQuarter < 2.0 * quintic(0.25) + 1e-15,
        "position.x(0.25) = 2 s(0.25)");
  t = 0.25;
  for (int k = 0; k < 2; ++k, t += h) check(step(f, t, h) == 0, "doStep to t = 0.5 again");
  check(get(f, positionX) == atHalf, "the replay from the restored state is bit-identical");
  check(f->freeState(f->instance, &saved) == 0, "free FMU state");
  finish(f);
  return failures != 0;
}

/* Prints where each mapped shared object comes from, one "lib PATH" line per object. */
static void printMappedLibraries(void) {
  FILE* maps = fopen("/proc/self/maps", "r");
  char line[8192];
  while (maps && fgets(line, sizeof line, maps)) {
    const char* path = strchr(line, '/');
    if (path && strstr(path, ".so")) printf("lib %s", path);
  }
  if (maps) fclose(maps);
}

static int run(Fmu* f, const char* dir, const char* token, int steps, double h, int n, char** vr) {
  f->instance = instantiate(f, dir, token);
  if (f->instance == NULL) {
    printf("FAILED: instantiate\n");
    return 1;
  }
  printMappedLibraries();
  check(initialize(f, steps * h) == 0, "initialize");
  for (int k = 0; k < steps; ++k) {
    check(step(f, k * h, h) == 0, "doStep");
    printf("step %d", k + 1);
    for (int i = 0; i < n; ++i) printf(" %a", get(f, (uint32_t)atoi(vr[i])));
    printf("\n");
  }
  finish(f);
  return failures != 0;
}

int main(int argc, char** argv) {
  if (argc < 5) {
    fprintf(stderr, "usage: fmi_driver pd|quintic|run VERSION DIR TOKEN ...\n");
    return 2;
  }
  Fmu f;
  const int version = atoi(argv[2]);
  openFmu(&f, version, argv[3]);
  if (strcmp(argv[1], "pd") == 0 && argc == 14) return pd(&f, argv[3], argv[4], argv + 5);
  if (strcmp(argv[1], "quintic") == 0 && argc == 9) return trajectory(&f, argv[3], argv[4], argv + 5);
  if (strcmp(argv[1], "run") == 0 && argc >= 7)
    return run(&f, argv[3], argv[4], atoi(argv[5]), strtod(argv[6], NULL), argc - 7, argv + 7);
  fprintf(stderr, "fmi_driver: bad arguments\n");
  return 2;
}
