/* The FMI 2.0 common and Co-Simulation functions the hand-written test FMU does not support (other
 * types, derivatives, asynchronous steps): each is exported, logs that it is not supported and
 * returns an error. Get/set of an empty list succeed. Parameters are unused on purpose (built with
 * -Wno-unused-parameter); pointer types are written as void*. */
#include <stddef.h>

#define EXPORT __attribute__((visibility("default")))
#define UNSUPPORTED(name) return lag_gain_unsupported(c, #name)

int lag_gain_unsupported(void* instance, const char* function);

#define GET_SET(T)                                                                           \
  EXPORT int fmi2Get##T(void* c, const unsigned vr[], size_t nvr, void* values) {            \
    if (nvr == 0) return 0;                                                                  \
    UNSUPPORTED(fmi2Get##T);                                                                 \
  }                                                                                          \
  EXPORT int fmi2Set##T(void* c, const unsigned vr[], size_t nvr, const void* values) {      \
    if (nvr == 0) return 0;                                                                  \
    UNSUPPORTED(fmi2Set##T);                                                                 \
  }
GET_SET(Boolean)
GET_SET(String)
EXPORT int fmi2SetInteger(void* c, const unsigned vr[], size_t nvr, const int values[]) {
  if (nvr == 0) return 0;
  UNSUPPORTED(fmi2SetInteger of an output);
}

EXPORT int fmi2GetDirectionalDerivative(void* c, const unsigned unknowns[], size_t nUnknowns, const unsigned knowns[],
                                        size_t nKnowns, const double dvKnown[], double dvUnknown[]) {
  UNSUPPORTED(fmi2GetDirectionalDerivative);
}
EXPORT int fmi2SetRealInputDerivatives(void* c, const unsigned vr[], size_t nvr, const int orders[],
                                       const double values[]) {
  UNSUPPORTED(fmi2SetRealInputDerivatives);
}
EXPORT int fmi2GetRealOutputDerivatives(void* c, const unsigned vr[], size_t nvr, const int orders[], double values[]) {
  UNSUPPORTED(fmi2GetRealOutputDerivatives);
}
EXPORT int fmi2CancelStep(void* c) { UNSUPPORTED(fmi2CancelStep); }
EXPORT int fmi2GetStatus(void* c, int kind, int* value) { UNSUPPORTED(fmi2GetStatus); }
EXPORT int fmi2GetRealStatus(void* c, int kind, double* value) { UNSUPPORTED(fmi2GetRealStatus); }
EXPORT int fmi2GetIntegerStatus(void* c, int kind, int* value) { UNSUPPORTED(fmi2GetIntegerStatus); }
EXPORT int fmi2GetStringStatus(void* c, int kind, const char** value) { UNSUPPORTED(fmi2GetStringStatus); }
