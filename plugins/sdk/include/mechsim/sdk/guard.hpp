#pragma once
// Runs a body that may throw and turns any exception into an Outcome, for Mechanism implementations
// (no C++ exception crosses the plugin boundary).
#include <exception>
#include <string>

#include "mechsim/mechanism.hpp"

namespace mechsim::sdk {

template <class Body>
Outcome guardOutcome(const char* call, Body&& body) noexcept {
  try {
    body();
    return Outcome::success();
  } catch (const std::exception& e) {
    return Outcome::failure(std::string(call) + ": " + e.what());
  } catch (...) {
    return Outcome::failure(std::string(call) + ": unknown exception", Status::fatal);
  }
}

}  // namespace mechsim::sdk
