/* The model of the hand-written test FMU (plain C, no mechsim or FMI header), shared by its FMI 3.0
 * and FMI 2.0 variants:
 *   first-order lag  y' = (u - y) / T,  y(0) = y0
 *   feedthrough gain g = k v
 * doStep advances the lag by the exact solution for an input held over the step,
 * y(t + h) = u + (y(t) - u) exp(-h / T), so its only error is round-off.
 * Value references (the same in both variants): 0 time, 1 T, 2 k, 3 u, 4 v, 5 y, 6 y0, 7 g,
 * 8 steps (an integer output: the number of steps taken).
 * Non-finite values are refused, and so is every call the FMI state machine does not allow in the
 * phase; an FMU state (get/set, serialized) is the ModelState below. */
#ifndef LAG_GAIN_MODEL_H
#define LAG_GAIN_MODEL_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lag_gain_faults.h"

enum { VR_TIME, VR_T, VR_K, VR_U, VR_V, VR_Y, VR_Y0, VR_G, VR_STEPS, VR_COUNT };
enum Phase { INSTANTIATED, INITIALIZATION, STEPPING, TERMINATED };
enum { OK = 0, ERROR = 3 }; /* status values, the same in FMI 2.0 and 3.0 */

typedef void (*ModelLog)(void* model, int status, const char* message);

/* What an FMU state holds: everything that changes after instantiation. */
typedef struct {
  double value[VR_COUNT]; /* real variables by value reference (VR_STEPS unused) */
  int steps;
  enum Phase phase;
  double firstStep; /* 0 before the first doStep */
} ModelState;

typedef struct {
  ModelState s;
  char name[256];
  ModelLog log;
  int reads;      /* LAG_GAIN_FAULT_STATEFUL_GET: gets since the last step */
  double stepped; /* LAG_GAIN_FAULT_LATE_UNSAVED_STATE: time stepped since instantiation */
} Model;

/* The state right after instantiation (also after reset). */
static void model_reset(Model* m) {
  memset(&m->s, 0, sizeof m->s);
  m->s.value[VR_T] = 0.1;
  m->s.value[VR_K] = 2.0;
}

/* `m` is zeroed (calloc). */
static void model_init(Model* m, const char* name, ModelLog log) {
  model_reset(m);
  m->log = log;
  snprintf(m->name, sizeof m->name, "%s", name ? name : "");
}

static int model_fail(Model* m, const char* what) {
  if (m->log) m->log(m, ERROR, what);
  return ERROR;
}

static void model_outputs(Model* m) { m->s.value[VR_G] = m->s.value[VR_K] * m->s.value[VR_V]; }

static int model_set(Model* m, unsigned vr, double x) {
  char text[160];
  if (!isfinite(x) && !LAG_GAIN_HAS_FAULT(ACCEPT_NAN)) {
    snprintf(text, sizeof text, "set: value reference %u: %g is not a finite value", vr, x);
    return model_fail(m, text);
  }
  if (m->s.phase != TERMINATED && (vr == VR_U || vr == VR_V || vr == VR_K ||
      ((vr == VR_T || vr == VR_Y0) && (m->s.phase == INSTANTIATED || m->s.phase == INITIALIZATION)))) {
    m->s.value[vr] = x;
    model_outputs(m);
    return OK;
  }
  snprintf(text, sizeof text, "set: value reference %u cannot be set now", vr);
  return model_fail(m, text);
}

static int model_get(Model* m, unsigned vr, double* x) {
  if (vr >= VR_COUNT || vr == VR_STEPS) return model_fail(m, "get: no real variable with this value reference");
  *x = m->s.value[vr];
  if (LAG_GAIN_HAS_FAULT(STATEFUL_GET)) ++m->reads;
  if (LAG_GAIN_HAS_FAULT(LATE_UNSAVED_STATE) && vr == VR_Y && m->stepped > 0.07) *x += m->stepped - 0.07;
  return OK;
}

static int model_exit_initialization(Model* m) {
  char text[160];
  if (!(m->s.value[VR_T] > 0)) {
    snprintf(text, sizeof text, "T = %g s: the time constant must be > 0", m->s.value[VR_T]);
    return model_fail(m, text);
  }
  m->s.value[VR_Y] = m->s.value[VR_Y0];
  model_outputs(m);
  m->s.phase = STEPPING;
  return OK;
}

static int model_terminate(Model* m) {
  if (m->s.phase != STEPPING && !LAG_GAIN_HAS_FAULT(TERMINATE_ANYTIME))
    return model_fail(m, "terminate: not in step mode");
  m->s.phase = TERMINATED;
  return OK;
}

static int model_step(Model* m, double t, double h) {
  const double u = m->s.value[VR_U] + (LAG_GAIN_HAS_FAULT(STATEFUL_GET) ? 1e-3 * m->reads : 0.0);
  const double advance = LAG_GAIN_HAS_FAULT(FIXED_INTERNAL_STEP) ? 1e-3 : h;
  if (m->s.phase != STEPPING) return model_fail(m, "doStep: not in step mode");
  if (fabs(t - m->s.value[VR_TIME]) > 1e-9 * (1 + fabs(t)) || !(h > 0)) return model_fail(m, "doStep: wrong time or step");
  if (LAG_GAIN_HAS_FAULT(FIXED_STEP) && m->s.firstStep > 0 && h != m->s.firstStep)
    return model_fail(m, "doStep: only the first step size is accepted");
  if (m->s.firstStep == 0) m->s.firstStep = h;
  m->s.value[VR_Y] = u + (m->s.value[VR_Y] - u) * exp(-advance / m->s.value[VR_T]);
  m->s.value[VR_TIME] = t + h;
  ++m->s.steps;
  m->reads = 0;
  m->stepped += h;
  return OK;
}

/* FMU states: a ModelState copied out of and into the model; serialized as its bytes. */
static void model_save(const Model* m, ModelState* state) {
  *state = m->s;
  if (LAG_GAIN_HAS_FAULT(LOSSY_STATE)) state->value[VR_TIME] = 0.0;
}

static void model_load(Model* m, const ModelState* state) { m->s = *state; }

#endif
