#pragma once
// The FMI Co-Simulation state machine of an exported FMU, FMI 3.0 (§4.2.1) and FMI 2.0 (§4.2.4) in one
// table: which call is allowed in which state. A call the table refuses returns an error status,
// logs the call and the state, and leaves the state as it was (the FMU did nothing). The transitions
// themselves are made by FmuInstance.
//
// This FMU supports a subset of what the standards allow: no Event, Configuration or Intermediate
// Update mode (no clocks, no structural parameters, no early return), and FMU states can be taken
// only in Step Mode (the component's saveState contract).
#include <cstdint>

namespace mechsim::fmi {

enum class FmuState : std::uint8_t {
  instantiated,    // after instantiate or reset
  initialization,  // Initialization Mode
  stepping,        // FMI 3.0 Step Mode / FMI 2.0 stepComplete
  stepFailed,      // FMI 2.0 only: doStep returned discard
  terminated,
  error,   // a call returned error: only restoring an FMU state, reset, free (and reading values)
  fatal,   // a call returned fatal: only free
};
inline constexpr int kFmuStateCount = 7;

enum class Call : std::uint8_t {
  setDebugLogging,
  freeInstance,
  setupExperiment,  // FMI 2.0
  enterInitialization,
  exitInitialization,
  terminate,
  reset,
  getValues,
  setValues,
  doStep,
  getFmuState,
  setFmuState,
  freeFmuState,  // also serialize, size and deserialize: they touch only the state object
  getStatus,     // FMI 2.0 fmi2Get*Status
};
inline constexpr int kCallCount = 14;

bool allowed(Call call, FmuState state) noexcept;
const char* toString(FmuState state) noexcept;

}  // namespace mechsim::fmi
