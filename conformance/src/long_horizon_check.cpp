// component.long_horizon: component.determinism over a long run. Two fresh instances making the
// same calls stay bit-identical for 1 s of simulated time, and a state saved at several points along
// it, restored at the end and stepped again repeats what followed it. State that only starts to
// matter later in a run (an unsaved counter, a history that fills up) escapes the standard run's 20 ms.
#include "component_harness.hpp"
#include "mechsim/conformance/component_checks.hpp"
#include "mechsim/conformance/isolation.hpp"
#include "text.hpp"

namespace mechsim::conformance {

namespace {

constexpr int kHorizonSteps = 1000;  // 1 s of kStepSize
constexpr int kReplaySteps = 5;      // stepped again after each restore, within the horizon
// Steps after which the state is saved.
constexpr int kCheckpoints[] = {50, 250, 500, kHorizonSteps - kReplaySteps};

// Rows `from` to `from + count` of a trace.
Trace rows(const Trace& t, std::size_t from, std::size_t count) {
  Trace r;
  for (std::size_t k = from; k <= from + count; ++k) {
    r.times.push_back(t.times[k]);
    r.outputs.push_back(t.outputs[k]);
    r.warnings.push_back(t.warnings[k]);
  }
  return r;
}

// A fresh run over the horizon, saving the state at the checkpoints if `saves` (both runs save, as
// saving may restart an integrator: the calls, not only the inputs, are the same).
std::string longRun(Component& c, const Stimulus& inputs, bool saves, Trace& trace, std::vector<ComponentState>& saved) {
  if (auto e = initialize(c, inputs, trace); !e.empty()) return e;
  std::string after;  // "after saveState at t = ... s: " for the step right after a save
  for (int k = 1; k <= kHorizonSteps; ++k) {
    if (auto e = step(c, inputs, kStepSize, trace); !e.empty()) return after + e;
    after.clear();
    for (int at : kCheckpoints)
      if (saves && k == at) {
        const std::string call = "saveState at t = " + str(trace.times.back()) + " s";
        progress(call);
        saved.emplace_back();
        if (auto e = callError(c, call, c.saveState(saved.back())); !e.empty()) return e;
        after = "the step after " + call + ": ";
      }
  }
  return {};
}

}  // namespace

Finding checkLongHorizon(const ComponentFactory& make) {
  const ComponentInfo info = make()->info();
  const Stimulus inputs = startInputs(info);
  const bool saves = info.canGetAndSetState;
  const std::string span = std::to_string(kHorizonSteps) + " steps (" + str(kHorizonSteps * kStepSize) + " s)";

  auto c = make();
  Trace first;
  std::vector<ComponentState> saved;
  if (auto e = longRun(*c, inputs, saves, first, saved); !e.empty()) return failed("first run: " + e);
  {
    auto other = make();
    Trace second;
    std::vector<ComponentState> unused;
    if (auto e = longRun(*other, inputs, saves, second, unused); !e.empty()) return failed("second run: " + e);
    if (auto d = compareTraces(info, first, second); !d.empty())
      return failed("two fresh instances with the same inputs differ over " + span + ": " + d);
  }
  if (!saves) return passed("two runs of " + span + " identical (the component cannot save its state)");

  std::string points;
  for (std::size_t i = 0; i < saved.size(); ++i) {
    const std::size_t at = static_cast<std::size_t>(kCheckpoints[i]);
    const std::string when = "t = " + str(first.times[at]) + " s";
    progress("restoreState of the state saved at " + when + ", after " + span);
    if (auto e = callError(*c, "restoreState (saved at " + when + ")", c->restoreState(saved[i])); !e.empty())
      return failed(e);
    Trace again;
    if (auto e = record(*c, first.times[at], Status::ok, again); !e.empty()) return failed(e);
    for (int k = 0; k < kReplaySteps; ++k)
      if (auto e = step(*c, inputs, kStepSize, again); !e.empty())
        return failed("after restoring the state saved at " + when + ": " + e);
    if (auto d = compareTraces(info, rows(first, at, kReplaySteps), again); !d.empty())
      return failed("restoring at the end of " + span + " the state saved at " + when +
                    " and stepping again differs from the first time: " + d);
    points += (i ? ", " : "") + str(first.times[at]);
  }
  return passed("two runs of " + span + " identical; the states saved at t = " + points + " s restored at the end " +
                "and stepped " + std::to_string(kReplaySteps) + " times repeat the first run");
}

}  // namespace mechsim::conformance
