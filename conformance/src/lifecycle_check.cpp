// component.lifecycle: out-of-order and malformed calls are refused with an error, never crash.
#include <cmath>
#include <limits>

#include "component_harness.hpp"
#include "mechsim/conformance/component_checks.hpp"
#include "mechsim/conformance/isolation.hpp"
#include "text.hpp"

namespace mechsim::conformance {

namespace {

class Expectations {
 public:
  explicit Expectations(Component& c) : c_(c) {}

  // `call` must be refused: an error (or fatal/discard) status with a message.
  template <class Call>
  void refused(const std::string& call, Call&& invoke) {
    progress(call);
    const Status s = invoke();
    if (succeeded(s))
      problems.push_back(call + " returned " + toString(s) + " instead of an error");
    else if (c_.lastMessage().empty())
      problems.push_back(call + " returned " + toString(s) + " with an empty lastMessage()");
  }
  // `call` must succeed; returns false (and records why) if not.
  template <class Call>
  bool accepted(const std::string& call, Call&& invoke) {
    progress(call);
    const std::string e = callError(c_, call, invoke());
    if (!e.empty()) problems.push_back(e);
    return e.empty();
  }

  std::vector<std::string> problems;

 private:
  Component& c_;
};

}  // namespace

Finding checkLifecycle(const ComponentFactory& make) {
  {
    progress("destroying a fresh instance");
    make().reset();
    auto c = make();
    progress("enterInitialization, then destroying the instance during initialization");
    c->enterInitialization(kTolerance, kStartTime, kStopTime);
  }

  auto c = make();
  const ComponentInfo& info = c->info();
  const Stimulus inputs = startInputs(info);
  const auto outputs = refsWith(info, Causality::output);
  ValueRef unknown = 0;
  for (const auto& v : info.variables) unknown = std::max(unknown, v.valueRef + 1000);
  double value = 0.0;
  const double h = kStepSize, nan = std::numeric_limits<double>::quiet_NaN();

  Expectations x(*c);
  x.refused("doStep(0, h) on a fresh instance", [&] { return c->doStep(kStartTime, h); });
  x.refused("exitInitialization() on a fresh instance", [&] { return c->exitInitialization(); });
  x.refused("terminate() on a fresh instance", [&] { return c->terminate(); });
  x.refused("enterInitialization with stopTime < startTime", [&] { return c->enterInitialization(kTolerance, 1.0, 0.0); });

  if (!x.accepted("enterInitialization", [&] { return c->enterInitialization(kTolerance, kStartTime, kStopTime); }))
    return failed(joinProblems(x.problems));
  x.refused("enterInitialization() twice", [&] { return c->enterInitialization(kTolerance, kStartTime, kStopTime); });
  x.refused("doStep during initialization", [&] { return c->doStep(kStartTime, h); });
  if (!x.accepted("setReal(inputs) during initialization",
                  [&] { return c->setReal(inputs.refs.data(), inputs.refs.size(), inputs.values.data()); }) ||
      !x.accepted("exitInitialization", [&] { return c->exitInitialization(); }))
    return failed(joinProblems(x.problems));

  x.refused("enterInitialization while stepping", [&] { return c->enterInitialization(kTolerance, kStartTime, kStopTime); });
  x.refused("exitInitialization while stepping", [&] { return c->exitInitialization(); });
  x.refused("doStep(t, 0)", [&] { return c->doStep(kStartTime, 0.0); });
  x.refused("doStep(t, -h)", [&] { return c->doStep(kStartTime, -h); });
  x.refused("doStep(t, NaN)", [&] { return c->doStep(kStartTime, nan); });
  x.refused("getReal of an unknown value reference", [&] { return c->getReal(&unknown, 1, &value); });
  x.refused("setReal of an unknown value reference", [&] { return c->setReal(&unknown, 1, &value); });
  x.refused("setReal(nullptr, 1, nullptr)", [&] { return c->setReal(nullptr, 1, nullptr); });
  x.refused("getReal(nullptr, 1, nullptr)", [&] { return c->getReal(nullptr, 1, nullptr); });
  if (!outputs.empty()) {
    value = 0.0;
    x.refused("setReal of output '" + nameOf(info, outputs[0]) + "'", [&] { return c->setReal(&outputs[0], 1, &value); });
  }
  x.accepted("doStep(t, h) after the refused calls", [&] { return c->doStep(kStartTime, h); });
  x.accepted("terminate()", [&] { return c->terminate(); });

  x.refused("doStep after terminate", [&] { return c->doStep(kStartTime + h, h); });
  if (!inputs.refs.empty())
    x.refused("setReal(input) after terminate", [&] { return c->setReal(inputs.refs.data(), 1, inputs.values.data()); });
  x.refused("enterInitialization after terminate", [&] { return c->enterInitialization(kTolerance, kStartTime, kStopTime); });
  x.refused("terminate() twice", [&] { return c->terminate(); });
  std::vector<double> values;
  const std::string read = readNumbers(*c, outputs, values);
  if (!read.empty()) x.problems.push_back("reading the outputs after terminate: " + read);

  if (!x.problems.empty()) return failed(joinProblems(x.problems));
  return passed("out-of-order, malformed and post-terminate calls refused with messages");
}

}  // namespace mechsim::conformance
