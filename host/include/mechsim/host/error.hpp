#pragma once
// The one exception type of the host: a scenario that cannot be built or a run that cannot go on.
// Its message is complete (file:line or component, call and time, and the reason).
#include <stdexcept>

namespace mechsim::host {

class HostError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mechsim::host
