#pragma once
// Simulated horizons of long closed-loop tests. The optimized build checks every bound over the
// full horizon. Under AddressSanitizer + UndefinedBehaviorSanitizer (about ten times slower) the
// same test runs a shortened horizon: the sanitizers look for memory and undefined-behaviour errors
// in the code paths, which the first part of a run exercises completely, and the CI budget
// (45 min on 2 cores for both builds) leaves no room for repeating minutes of simulation.
namespace mechsim::test {

inline constexpr bool kSanitizedBuild = MECHSIM_TEST_SANITIZED != 0;

inline constexpr double simulatedHorizon(double full, double sanitized) { return kSanitizedBuild ? sanitized : full; }

}  // namespace mechsim::test
