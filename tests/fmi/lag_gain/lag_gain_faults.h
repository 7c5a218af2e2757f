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

#ifndef LAG_GAIN_FAULT
#define LAG_GAIN_FAULT 0
#endif
#define LAG_GAIN_HAS_FAULT(f) (LAG_GAIN_FAULT == LAG_GAIN_FAULT_##f)

#endif
