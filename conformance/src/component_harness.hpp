#pragma once
// The standard run that the component checks share, and helpers to report calls that failed.
#include <string>
#include <vector>

#include "mechsim/component.hpp"

namespace mechsim::conformance {

inline constexpr double kTolerance = 1e-8;  // passed to enterInitialization
inline constexpr double kStartTime = 0.0;
inline constexpr double kStopTime = 10.0;
inline constexpr double kStepSize = 1e-3;
inline constexpr int kSteps = 20;

std::vector<ValueRef> refsWith(const ComponentInfo& info, Causality causality);
// The name of the variable with value reference `ref` ("#ref" if there is none).
std::string nameOf(const ComponentInfo& info, ValueRef ref);

// Values for the Float64 inputs, held over a run (inputs of the other types keep their start values).
struct Stimulus {
  std::vector<ValueRef> refs;
  std::vector<double> values;
};
// Every Float64 input at its start value.
Stimulus startInputs(const ComponentInfo& info);
// Reads `refs` into `values` through the get call of each one's type, as numbers: Int64 and
// Enumeration values, Boolean 0/1, a String as a 53-bit fingerprint of its text (FNV-1a), so that
// the kit's bit-for-bit comparisons see a String that differs. "" or the call that failed.
// A read that warns (an output read while undefined, sdk::ComponentBase::explainUndefined) adds its
// message to *warning when given.
std::string readNumbers(Component& c, const std::vector<ValueRef>& refs, std::vector<double>& values,
                        std::string* warning = nullptr);
// Every input moved off its start value by 1e-3 · max(1, |start|), so two instances differ.
Stimulus perturbedInputs(const ComponentInfo& info);
// Every input of `from` moved the same way off its value there.
Stimulus perturbedInputs(Stimulus from);

// Outputs after exitInitialization and after each step.
struct Trace {
  std::vector<double> times;
  std::vector<std::vector<double>> outputs;  // one row per time, in refsWith(info, output) order
  std::vector<std::string> warnings;         // per row: the message if the call warned, else ""
};

// "" if the call succeeded, else "<call> returned <status>: <message>".
std::string callError(const Component& c, const std::string& call, Status s);

// setReal of every input of the stimulus; "" or the reason it failed.
std::string setInputs(Component& c, const Stimulus& inputs);
// Appends the outputs at time t, and the warnings of the call that led there (`status`) and of the
// reads, to the trace; "" or the reason getReal failed.
std::string record(Component& c, double t, Status status, Trace& trace);
// Whether a warning up to row `row` of the trace names variable `name` (as a whole word).
bool warnedAbout(const Trace& trace, std::size_t row, const std::string& name);
// The first non-finite output in the trace ("" if none). An output may be NaN where a warning
// named it before (or with) that row: a documented singular output (e.g. Z-Y-Z rates at gimbal
// lock) is NaN with a warning, which is what a component should do there.
std::string firstNonFinite(const ComponentInfo& info, const Trace& trace);

// Start values in, enterInitialization, inputs, exitInitialization; records the first row.
// Returns "" or the reason it failed.
std::string initialize(Component& c, const Stimulus& inputs, Trace& trace);
// One step from trace.times.back() with the inputs set first; records a row.
std::string step(Component& c, const Stimulus& inputs, double h, Trace& trace);
// initialize + kSteps steps of kStepSize.
std::string standardRun(Component& c, const Stimulus& inputs, Trace& trace);

// "" if a and b are bit-identical, else which output first differs, when, and the two values.
std::string compareTraces(const ComponentInfo& info, const Trace& a, const Trace& b);

}  // namespace mechsim::conformance
