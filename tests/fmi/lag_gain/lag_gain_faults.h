/* Variants of the hand-written test FMU with one defect each, for the tests of the conformance kit's
 * FMU checks (tests/fmi/CMakeLists.txt builds one FMU per fault with -DLAG_GAIN_FAULT=...). The
 * correct FMU is built without LAG_GAIN_FAULT. */
#ifndef LAG_GAIN_FAULTS_H
#define LAG_GAIN_FAULTS_H

#define LAG_GAIN_FAULT_MISSING_FUNCTION 1 /* fmi3GetAdjointDerivative is not exported */
#define LAG_GAIN_FAULT_ANY_TOKEN 2        /* any instantiation token is accepted */
#define LAG_GAIN_FAULT_TERMINATE_ANYTIME 3 /* fmi3Terminate succeeds in every state */
#define LAG_GAIN_FAULT_ACCEPT_NAN 4       /* NaN and Inf are set like any value */
#define LAG_GAIN_FAULT_LOSSY_STATE 5      /* an FMU state does not keep the time */
#define LAG_GAIN_FAULT_FIXED_STEP 6       /* declares a variable step, refuses a step size other than the first */
#define LAG_GAIN_FAULT_FIXED_INTERNAL_STEP 7 /* every doStep advances the lag by 1 ms, whatever h is */
#define LAG_GAIN_FAULT_STATEFUL_GET 8        /* every get adds 1e-3 to the input u of the next step */
#define LAG_GAIN_FAULT_LATE_UNSAVED_STATE 9  /* y reads high by the time stepped beyond 70 ms, which no FMU state keeps */

#ifndef LAG_GAIN_FAULT
#define LAG_GAIN_FAULT 0
#endif
#define LAG_GAIN_HAS_FAULT(f) (LAG_GAIN_FAULT == LAG_GAIN_FAULT_##f)

#endif
