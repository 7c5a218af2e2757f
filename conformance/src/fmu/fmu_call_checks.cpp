// fmu.lifecycle and fmu.invalid_values: what the FMU itself does with calls a master must not make.
// The instances come from an unguarded import (ImportOptions::guardCalls = false), so each call
// reaches the FMU as it is. After a call returns error the standard allows only reset, getting and
// setting FMU states and freeing the instance (FMI 3.0 §2.2.3, FMI 2.0 §2.1.3), so each refused
// call gets a fresh instance.
#include <limits>

#include "component_harness.hpp"
#include "mechsim/conformance/fmu_checks.hpp"
#include "mechsim/conformance/isolation.hpp"
#include "text.hpp"

namespace mechsim::conformance {

namespace {

enum class Phase { instantiated, initialization, stepping, terminated };

const char* phaseName(Phase p) {
  switch (p) {
    case Phase::instantiated: return "Instantiated";
    case Phase::initialization: return "Initialization Mode";
    case Phase::stepping: return "Step Mode";
    case Phase::terminated: return "Terminated";
  }
  return "?";
}

// A fresh instance brought into `phase` by allowed calls; "" or why it could not be.
std::string bringTo(Component& c, Phase phase, const Stimulus& inputs) {
  Trace trace;
  if (phase == Phase::instantiated) return {};
  if (phase == Phase::initialization)
    return callError(c, "enterInitialization", c.enterInitialization(kTolerance, kStartTime, kStopTime));
  if (auto e = initialize(c, inputs, trace); !e.empty()) return e;
  if (auto e = step(c, inputs, kStepSize, trace); !e.empty()) return e;
  if (phase == Phase::terminated) return callError(c, "terminate", c.terminate());
  return {};
}

struct ForbiddenCall {
  Phase phase;
  std::string call;
  std::function<Status(Component&)> invoke;
};

}  // namespace

Finding checkFmuLifecycle(const ComponentFactory& unguarded) {
  const ComponentInfo info = unguarded()->info();
  const Stimulus inputs = startInputs(info);
  const auto outputs = refsWith(info, Causality::output);
  const double t1 = kStartTime + kStepSize;  // the time after bringTo's one step
  auto enter = [](Component& c) { return c.enterInitialization(kTolerance, kStartTime, kStopTime); };
  auto exit = [](Component& c) { return c.exitInitialization(); };
  auto terminate = [](Component& c) { return c.terminate(); };
  // The calls the state machine (FMI 3.0 §2.3.1, FMI 2.0 §4.2.4) does not allow in the phase.
  std::vector<ForbiddenCall> calls = {
      {Phase::instantiated, "DoStep", [](Component& c) { return c.doStep(kStartTime, kStepSize); }},
      {Phase::instantiated, "ExitInitializationMode", exit},
      {Phase::instantiated, "Terminate", terminate},
      {Phase::initialization, "EnterInitializationMode", enter},
      {Phase::initialization, "DoStep", [](Component& c) { return c.doStep(kStartTime, kStepSize); }},
      {Phase::stepping, "EnterInitializationMode", enter},
      {Phase::stepping, "ExitInitializationMode", exit},
      {Phase::terminated, "DoStep", [t1](Component& c) { return c.doStep(t1, kStepSize); }},
      {Phase::terminated, "EnterInitializationMode", enter},
  };
  if (!inputs.refs.empty()) {
    const ValueRef u = inputs.refs[0];
    const double x = inputs.values[0];
    calls.push_back({Phase::terminated, "Set of input '" + nameOf(info, u) + "'",
                     [u, x](Component& c) { return c.setReal(&u, 1, &x); }});
  }
  if (!outputs.empty()) {
    const ValueRef y = outputs[0];
    calls.push_back({Phase::stepping, "Set of output '" + nameOf(info, y) + "'", [y](Component& c) {
                       const double x = 0.0;
                       return c.setReal(&y, 1, &x);
                     }});
  }
  ValueRef unknown = 0;
  for (const auto& v : info.variables) unknown = std::max(unknown, v.valueRef + 1000);
  calls.push_back({Phase::stepping, "Get of the unknown value reference " + std::to_string(unknown),
                   [unknown](Component& c) {
                     double x = 0.0;
                     return c.getReal(&unknown, 1, &x);
                   }});

  std::vector<std::string> problems;
  for (const auto& f : calls) {
    const std::string what = f.call + " in " + phaseName(f.phase);
    auto c = unguarded();
    progress("bringing a fresh instance to " + std::string(phaseName(f.phase)));
    if (auto e = bringTo(*c, f.phase, inputs); !e.empty()) return failed("reaching " + std::string(phaseName(f.phase)) + ": " + e);
    progress(what);
    const Status s = f.invoke(*c);
    if (succeeded(s)) problems.push_back(what + " returned " + toString(s) + " instead of an error");
  }
  if (!problems.empty()) return failed(joinProblems(problems));
  return passed(std::to_string(calls.size()) + " forbidden calls, each on a fresh instance, refused by the FMU itself");
}

Finding checkFmuInvalidValues(const ComponentFactory& unguarded) {
  const ComponentInfo info = unguarded()->info();
  const Stimulus inputs = startInputs(info);
  const double kNonFinite[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity()};
  std::vector<std::string> problems;
  int calls = 0;
  for (const auto& v : info.variables) {
    if (v.causality != Causality::parameter && v.causality != Causality::input) continue;
    // A parameter on a fresh instance, an input while stepping.
    const Phase phase = v.causality == Causality::parameter ? Phase::instantiated : Phase::stepping;
    for (double x : kNonFinite) {
      auto c = unguarded();
      if (auto e = bringTo(*c, phase, inputs); !e.empty()) return failed("reaching " + std::string(phaseName(phase)) + ": " + e);
      const std::string call = "Set of '" + v.name + "' = " + str(x) + " in " + phaseName(phase);
      progress(call);
      ++calls;
      const Status s = c->setReal(&v.valueRef, 1, &x);
      if (succeeded(s)) problems.push_back(call + " returned " + toString(s) + " instead of an error");
    }
  }
  if (!problems.empty()) return failed(joinProblems(problems));
  return passed(std::to_string(calls) + " settings of NaN/±Inf parameters and inputs refused by the FMU itself");
}

}  // namespace mechsim::conformance
