#include "state_machine.hpp"

namespace mechsim::fmi {

namespace {

using Mask = std::uint8_t;
constexpr Mask bit(FmuState s) { return static_cast<Mask>(1u << static_cast<unsigned>(s)); }

constexpr Mask kInstantiated = bit(FmuState::instantiated);
constexpr Mask kInitialization = bit(FmuState::initialization);
constexpr Mask kStepping = bit(FmuState::stepping);
constexpr Mask kStepFailed = bit(FmuState::stepFailed);
constexpr Mask kTerminated = bit(FmuState::terminated);
constexpr Mask kError = bit(FmuState::error);
constexpr Mask kFatal = bit(FmuState::fatal);
constexpr Mask kAlive = kInstantiated | kInitialization | kStepping | kStepFailed | kTerminated | kError;

// One row per Call, in the order of the enum.
constexpr Mask kAllowed[kCallCount] = {
    /* setDebugLogging     */ kAlive,
    /* freeInstance        */ kAlive | kFatal,
    /* setupExperiment     */ kInstantiated,
    /* enterInitialization */ kInstantiated,
    /* exitInitialization  */ kInitialization,
    /* terminate           */ kInitialization | kStepping | kStepFailed,
    /* reset               */ kAlive,
    /* getValues           */ kAlive,
    /* setValues           */ kInstantiated | kInitialization | kStepping,
    /* doStep              */ kStepping,
    /* getFmuState         */ kStepping,
    /* setFmuState         */ kStepping | kStepFailed | kError,
    /* freeFmuState        */ kAlive,
    /* getStatus           */ kStepping | kStepFailed,
};

}  // namespace

bool allowed(Call call, FmuState state) noexcept {
  return (kAllowed[static_cast<int>(call)] & bit(state)) != 0;
}

const char* toString(FmuState state) noexcept {
  switch (state) {
    case FmuState::instantiated: return "instantiated";
    case FmuState::initialization: return "initialization mode";
    case FmuState::stepping: return "step mode";
    case FmuState::stepFailed: return "step failed";
    case FmuState::terminated: return "terminated";
    case FmuState::error: return "error";
    case FmuState::fatal: return "fatal";
  }
  return "?";
}

}  // namespace mechsim::fmi
