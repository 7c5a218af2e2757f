#pragma once
// An FMU the host cannot use. The message names the FMU file and the element (archive entry,
// modelDescription.xml line and element, binary, function) and the reason.
#include <stdexcept>

namespace mechsim::fmi {

class FmuError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mechsim::fmi
