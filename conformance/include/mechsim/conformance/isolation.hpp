#pragma once
// Runs each check in a child process (fork), so a check that crashes, aborts or hangs the component
// under test is reported as that check's failure instead of taking the kit down with it.
#include <functional>
#include <string>

#include "mechsim/conformance/result.hpp"

namespace mechsim::conformance {

struct IsolationOptions {
  bool fork = true;             // false: run in-process (for debuggers); a crash then ends the run
  unsigned timeoutSeconds = 120;  // a check still running after this is killed and fails
};

// Runs body (in a child process unless options.fork is false). An exception escaping body, a signal,
// a non-zero exit (e.g. a sanitizer report) or the timeout become a failed Finding that says what
// the check was doing at the time (the last progress() note).
Finding runIsolated(const std::function<Finding()>& body, const IsolationOptions& options);

// Notes what the running check is about to do, e.g. "doStep(0, 0.001) on a fresh instance", so that a
// crash report can name the call.
void progress(const std::string& step);

}  // namespace mechsim::conformance
