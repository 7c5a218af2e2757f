#pragma once
// Status values shared by every contract (FMI 3.0 semantics).

namespace mechsim {

enum class Status : int {
  ok = 0,       // the call did what was asked
  warning = 1,  // it did, but something is worth reporting (see the message)
  discard = 2,  // a step was not completed; the component can be restored and retried
  error = 3,    // the call failed; the instance stays usable after restoreState()/reset
  fatal = 4,    // the instance is unusable from now on
};

inline const char* toString(Status s) noexcept {
  switch (s) {
    case Status::ok: return "ok";
    case Status::warning: return "warning";
    case Status::discard: return "discard";
    case Status::error: return "error";
    case Status::fatal: return "fatal";
  }
  return "unknown";
}

// True for ok and warning: the results of the call can be used.
inline bool succeeded(Status s) noexcept { return s == Status::ok || s == Status::warning; }

}  // namespace mechsim
