// component.getters: reading variables is free of side effects. Runs that read nothing, once, or
// many times between steps give bit-identical outputs, so a host may read (record, connect, probe)
// as often as it likes. Run before component.determinism, whose save/step/restore/step reads the
// outputs once more on the second pass and would otherwise blame the state for a getter's effect.
#include "component_harness.hpp"
#include "mechsim/conformance/component_checks.hpp"
#include "mechsim/conformance/isolation.hpp"
#include "text.hpp"

namespace mechsim::conformance {

namespace {

constexpr int kRepeatedReads = 3;  // of all outputs at once, after one read of each variable alone

// Every variable read alone, then all outputs together kRepeatedReads times; "" or the failed call.
std::string readRepeatedly(Component& c) {
  std::vector<double> values;
  for (const auto& v : c.info().variables)
    if (auto e = readNumbers(c, {v.valueRef}, values); !e.empty()) return e;
  const auto outputs = refsWith(c.info(), Causality::output);
  for (int k = 0; k < kRepeatedReads; ++k)
    if (auto e = readNumbers(c, outputs, values); !e.empty()) return e;
  return {};
}

}  // namespace

Finding checkGetters(const ComponentFactory& make) {
  const Stimulus inputs = startInputs(make()->info());
  Trace once;  // the standard run: the outputs read once after each step
  {
    auto c = make();
    if (auto e = standardRun(*c, inputs, once); !e.empty()) return failed("reading once per step: " + e);
  }

  Trace many;
  {
    auto c = make();
    if (auto e = initialize(*c, inputs, many); !e.empty()) return failed(e);
    for (int k = 0; k < kSteps; ++k) {
      progress("reading every variable, then the outputs " + std::to_string(kRepeatedReads) + " times, at t = " +
               str(many.times.back()) + " s");
      if (auto e = readRepeatedly(*c); !e.empty()) return failed("reading repeatedly between steps: " + e);
      if (auto e = step(*c, inputs, kStepSize, many); !e.empty()) return failed("reading repeatedly between steps: " + e);
    }
  }
  if (auto d = compareTraces(make()->info(), once, many); !d.empty())
    return failed("reading every variable and then the outputs " + std::to_string(kRepeatedReads) +
                  " more times between steps changed the results of the steps that followed (a getter with a side "
                  "effect): " + d);

  // Nothing read between exitInitialization and the last step.
  auto c = make();
  Trace none;
  if (auto e = initialize(*c, inputs, none); !e.empty()) return failed(e);
  double t = none.times.back();
  for (int k = 0; k < kSteps; ++k, t += kStepSize) {
    progress("doStep(" + str(t) + ", h) without reading the outputs");
    if (auto e = setInputs(*c, inputs); !e.empty()) return failed(e);
    if (auto e = callError(*c, "doStep(" + str(t) + ", " + str(kStepSize) + ")", c->doStep(t, kStepSize)); !e.empty())
      return failed(e);
  }
  Trace lastOnce{{once.times.front(), once.times.back()}, {once.outputs.front(), once.outputs.back()}, {"", ""}};
  if (auto e = record(*c, t, Status::ok, none); !e.empty()) return failed(e);
  if (auto d = compareTraces(c->info(), lastOnce, none); !d.empty())
    return failed("the outputs after " + std::to_string(kSteps) +
                  " steps without reads differ from those of the run that read them once per step (a getter with a "
                  "side effect): " + d);
  return passed("the outputs of " + std::to_string(kSteps) +
                " steps are bit-identical whether read not at all, once, or every variable and then " +
                std::to_string(kRepeatedReads) + " more times between steps");
}

}  // namespace mechsim::conformance
