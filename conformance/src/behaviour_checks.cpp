// component.run, component.determinism, component.independence, component.threads and
// component.step_size: what a component computes, run against itself.
#include <atomic>
#include <cmath>
#include <thread>

#include "component_harness.hpp"
#include "mechsim/conformance/component_checks.hpp"
#include "mechsim/conformance/isolation.hpp"
#include "text.hpp"

namespace mechsim::conformance {

namespace {

// Runs the standard run on a fresh instance; "" or the reason it failed.
std::string freshRun(const ComponentFactory& make, const Stimulus& inputs, Trace& trace) {
  auto c = make();
  return standardRun(*c, inputs, trace);
}

}  // namespace

Finding checkStandardRun(const ComponentFactory& make) {
  auto c = make();
  Trace trace;
  if (auto e = standardRun(*c, startInputs(c->info()), trace); !e.empty())
    return failed("the standard run with start values failed: " + e);
  if (auto e = firstNonFinite(c->info(), trace); !e.empty()) return failed("non-finite " + e);
  for (const auto& v : c->info().variables) {
    std::vector<double> value;
    if (auto e = readNumbers(*c, {v.valueRef}, value); !e.empty()) return failed(e);
    const double x = value[0];
    if (!std::isfinite(x) && !(std::isnan(x) && warnedAbout(trace, trace.warnings.size() - 1, v.name)))
      return failed("'" + v.name + "' = " + str(x) + " after the standard run");
  }
  return passed("exitInitialization and " + std::to_string(kSteps) + " steps of " + str(kStepSize) +
                " s with start values; every output finite or NaN after a warning naming it");
}

Finding checkDeterminism(const ComponentFactory& make) {
  Trace first, second;
  const auto inputs = startInputs(make()->info());
  if (auto e = freshRun(make, inputs, first); !e.empty()) return failed("first run: " + e);
  if (auto e = freshRun(make, inputs, second); !e.empty()) return failed("second run: " + e);
  auto c = make();
  if (auto e = compareTraces(c->info(), first, second); !e.empty())
    return failed("two fresh instances with the same inputs differ: " + e);
  if (!c->info().canGetAndSetState) return passed("two runs identical (the component cannot save its state)");

  Trace before;
  if (auto e = initialize(*c, inputs, before); !e.empty()) return failed(e);
  for (int k = 0; k < kSteps / 2; ++k)
    if (auto e = step(*c, inputs, kStepSize, before); !e.empty()) return failed(e);
  ComponentState saved;
  progress("saveState after " + std::to_string(kSteps / 2) + " steps");
  if (auto e = callError(*c, "saveState", c->saveState(saved)); !e.empty()) return failed(e);
  const Trace start{{before.times.back()}, {before.outputs.back()}, {before.warnings.back()}};
  Trace onward = start, again = start;
  for (int k = 0; k < kSteps / 2; ++k)
    if (auto e = step(*c, inputs, kStepSize, onward); !e.empty()) return failed(e);
  progress("restoreState");
  if (auto e = callError(*c, "restoreState", c->restoreState(saved)); !e.empty()) return failed(e);
  Trace restored;
  if (auto e = record(*c, start.times.back(), Status::ok, restored); !e.empty()) return failed(e);
  if (auto e = compareTraces(c->info(), start, restored); !e.empty())
    return failed("outputs right after restoreState differ from those at saveState: " + e);
  for (int k = 0; k < kSteps / 2; ++k)
    if (auto e = step(*c, inputs, kStepSize, again); !e.empty()) return failed("after restoreState: " + e);
  if (auto e = compareTraces(c->info(), onward, again); !e.empty())
    return failed("stepping again after restoreState differs from the first time: " + e);
  return passed("two runs identical; save, step, restore, step identical");
}

Finding checkIndependence(const ComponentFactory& make) {
  const ComponentInfo info = make()->info();
  const Stimulus inA = startInputs(info), inB = perturbedInputs(info);
  Trace aloneA, aloneB;
  if (auto e = freshRun(make, inA, aloneA); !e.empty()) return failed("instance A alone: " + e);
  if (auto e = freshRun(make, inB, aloneB); !e.empty())
    return failed("instance B alone (inputs moved by 1e-3 relative): " + e);

  // Every call alternates between the two instances, so any state they share shows.
  auto a = make(), b = make();
  Trace ta, tb;
  auto both = [&](const std::string& call, auto&& f) -> std::string {
    progress(call + " on A, then on B");
    if (auto e = callError(*a, call + " on A", f(*a, inA)); !e.empty()) return e;
    return callError(*b, call + " on B", f(*b, inB));
  };
  auto setIn = [](Component& c, const Stimulus& s) { return c.setReal(s.refs.data(), s.refs.size(), s.values.data()); };
  std::string e = both("enterInitialization", [](Component& c, const Stimulus&) {
    return c.enterInitialization(kTolerance, kStartTime, kStopTime);
  });
  if (e.empty()) e = both("setReal(inputs)", setIn);
  if (e.empty()) e = both("exitInitialization", [](Component& c, const Stimulus&) { return c.exitInitialization(); });
  if (e.empty()) e = record(*a, kStartTime, Status::ok, ta);
  if (e.empty()) e = record(*b, kStartTime, Status::ok, tb);
  for (int k = 0; k < kSteps && e.empty(); ++k) {
    const double t = ta.times.back();  // the communication points of step(), so both runs see the same times
    e = both("setReal(inputs)", setIn);
    if (e.empty())
      e = both("doStep", [&](Component& c, const Stimulus&) { return c.doStep(t, kStepSize); });
    if (e.empty()) e = record(*a, t + kStepSize, Status::ok, ta);
    if (e.empty()) e = record(*b, t + kStepSize, Status::ok, tb);
  }
  if (!e.empty()) return failed("alternating calls: " + e);
  if (auto d = compareTraces(info, aloneA, ta); !d.empty())
    return failed("instance A changed when calls to instance B were interleaved (shared hidden state): " + d);
  if (auto d = compareTraces(info, aloneB, tb); !d.empty())
    return failed("instance B changed when calls to instance A were interleaved (shared hidden state): " + d);
  return passed(inA.refs.empty() ? "alternating calls on two instances change nothing (no inputs to vary)"
                                 : "alternating calls on two instances with different inputs change nothing");
}

Finding checkThreads(const ComponentFactory& make) {
  const ComponentInfo info = make()->info();
  const Stimulus inA = startInputs(info), inB = perturbedInputs(info);
  Trace aloneA, aloneB;
  if (auto e = freshRun(make, inA, aloneA); !e.empty()) return failed("instance A alone: " + e);
  if (auto e = freshRun(make, inB, aloneB); !e.empty()) return failed("instance B alone: " + e);
  constexpr int kRounds = 3;  // a race shows only sometimes; a few rounds make it likelier
  for (int round = 0; round < kRounds; ++round) {
    auto a = make(), b = make();
    Trace ta, tb;
    std::string ea, eb;
    std::atomic<int> ready{0};
    auto run = [&ready](Component& c, const Stimulus& in, Trace& t, std::string& e) {
      ready.fetch_add(1);
      while (ready.load() < 2) std::this_thread::yield();  // start together
      e = standardRun(c, in, t);
    };
    progress("standard runs of two instances on two threads, round " + std::to_string(round + 1));
    std::thread threadA(run, std::ref(*a), std::cref(inA), std::ref(ta), std::ref(ea));
    std::thread threadB(run, std::ref(*b), std::cref(inB), std::ref(tb), std::ref(eb));
    threadA.join();
    threadB.join();
    if (!ea.empty()) return failed("instance A on a thread: " + ea);
    if (!eb.empty()) return failed("instance B on a thread: " + eb);
    if (auto d = compareTraces(info, aloneA, ta); !d.empty())
      return failed("instance A stepped concurrently with B differs from A alone (round " + std::to_string(round + 1) +
                    "): " + d);
    if (auto d = compareTraces(info, aloneB, tb); !d.empty())
      return failed("instance B stepped concurrently with A differs from B alone (round " + std::to_string(round + 1) +
                    "): " + d);
  }
  return passed(std::to_string(kRounds) + " rounds of two instances on two threads identical to sequential runs");
}

Finding checkStepSize(const ComponentFactory& make) {
  auto c = make();
  const Stimulus inputs = startInputs(c->info());
  Trace trace;
  if (auto e = initialize(*c, inputs, trace); !e.empty()) return failed(e);
  if (c->info().canHandleVariableStepSize) {
    for (double h : {1e-3, 2.5e-3, 0.5e-3, 1e-3, 4e-3, 0.25e-3})
      if (auto e = step(*c, inputs, h, trace); !e.empty())
        return failed("declares canHandleVariableStepSize but " + e);
    if (auto e = firstNonFinite(c->info(), trace); !e.empty()) return failed("with varying steps, non-finite " + e);
    return passed("steps of 1, 2.5, 0.5, 1, 4 and 0.25 ms accepted, as declared");
  }
  if (auto e = step(*c, inputs, kStepSize, trace); !e.empty()) return failed(e);
  const double t = trace.times.back();
  progress("doStep with a step size other than the first");
  const Status s = c->doStep(t, 2.0 * kStepSize);
  if (succeeded(s))
    return failed("declares a fixed step size but accepted doStep(" + str(t) + ", " + str(2 * kStepSize) +
                  ") after a first step of " + str(kStepSize) + " s");
  if (c->lastMessage().empty()) return failed("refused a different step size without a message");
  if (auto e = step(*c, inputs, kStepSize, trace); !e.empty())
    return failed("after refusing a different step size, the first step size failed: " + e);
  return passed("a fixed step size is kept and a different one refused, as declared");
}

}  // namespace mechsim::conformance
