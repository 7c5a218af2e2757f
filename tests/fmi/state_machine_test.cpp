// The state table against the call sequences of FMI 3.0 §4.2.1 and FMI 2.0 §4.2.4.
#include <gtest/gtest.h>

#include "state_machine.hpp"

namespace mechsim::fmi {
namespace {

using S = FmuState;

std::vector<S> allowedStates(Call c) {
  std::vector<S> states;
  for (int s = 0; s < kFmuStateCount; ++s)
    if (allowed(c, static_cast<S>(s))) states.push_back(static_cast<S>(s));
  return states;
}

TEST(FmiStateMachine, EachCallIsAllowedExactlyWhereTheStandardsAllowIt) {
  using V = std::vector<S>;
  EXPECT_EQ(allowedStates(Call::setupExperiment), V{S::instantiated});
  EXPECT_EQ(allowedStates(Call::enterInitialization), V{S::instantiated});
  EXPECT_EQ(allowedStates(Call::exitInitialization), V{S::initialization});
  EXPECT_EQ(allowedStates(Call::doStep), V{S::stepping});
  EXPECT_EQ(allowedStates(Call::terminate), (V{S::initialization, S::stepping, S::stepFailed}));
  // Parameters and inputs are set before and during initialisation and while stepping, never after
  // termination or an error.
  EXPECT_EQ(allowedStates(Call::setValues), (V{S::instantiated, S::initialization, S::stepping}));
  // After fmi3Error / fmi2Error: restore an FMU state, reset or free (FMI 3.0 §2.2.3).
  EXPECT_EQ(allowedStates(Call::setFmuState), (V{S::stepping, S::stepFailed, S::error}));
  EXPECT_TRUE(allowed(Call::reset, S::error));
  EXPECT_FALSE(allowed(Call::reset, S::fatal));
  // After fatal only freeInstance.
  for (int c = 0; c < kCallCount; ++c)
    EXPECT_EQ(allowed(static_cast<Call>(c), S::fatal), static_cast<Call>(c) == Call::freeInstance) << c;
  EXPECT_EQ(allowedStates(Call::getStatus), (V{S::stepping, S::stepFailed}));
}

TEST(FmiStateMachine, StatesHaveNamesForTheLog) {
  for (int s = 0; s < kFmuStateCount; ++s) EXPECT_STRNE(toString(static_cast<S>(s)), "?");
}

}  // namespace
}  // namespace mechsim::fmi
