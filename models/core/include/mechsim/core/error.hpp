#pragma once
// Errors raised inside models. They never leave a plugin: the plugin layer turns them into a Status
// and a message. The message names the element (leg, chain, joint) and the reason.
#include <stdexcept>
#include <string>

namespace mechsim::core {

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The target lies outside the workspace (e.g. a leg cannot reach its attachment point).
class UnreachableError : public ModelError {
 public:
  using ModelError::ModelError;
};

// The configuration is singular (a Jacobian loses rank, a joint axis aligns with another).
class SingularityError : public ModelError {
 public:
  using ModelError::ModelError;
};

// Parameters or inputs that the model refuses (non-finite, not positive definite, out of range).
class InvalidInputError : public ModelError {
 public:
  using ModelError::ModelError;
};

}  // namespace mechsim::core
