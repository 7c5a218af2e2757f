// component.feedthrough: an output that declares no dependency on an input does not move when only
// that input is set. (A dependency declared but not used is harmless: it only orders the exchange.)
// Tried from two operating points, the start values and every input moved: at the start values a
// rate input is often 0, which hides every term it multiplies (v = J(x)^-1 x_dot does not move with
// x while x_dot = 0).
#include <algorithm>
#include <cstring>

#include "component_harness.hpp"
#include "mechsim/conformance/component_checks.hpp"
#include "mechsim/conformance/isolation.hpp"
#include "text.hpp"

namespace mechsim::conformance {

Finding checkFeedthrough(const ComponentFactory& make) {
  const ComponentInfo info = make()->info();
  const Stimulus start = startInputs(info);
  const auto outputs = refsWith(info, Causality::output);
  if (start.refs.empty() || outputs.empty()) return passed("no inputs or no outputs: nothing to feed through");

  std::vector<std::string> problems;
  std::size_t independent = 0;  // (input, output) pairs declared without feedthrough
  const Stimulus points[] = {start, perturbedInputs(start)};
  for (const Stimulus& inputs : points) {
    const Stimulus moved = perturbedInputs(inputs);
    const std::string point = &inputs == &points[0] ? "at the start values" : "with every input moved";
    for (std::size_t j = 0; j < inputs.refs.size(); ++j) {
      // A fresh instance one step in, then only input j moved: the outputs are read before any step.
      auto c = make();
      Trace trace;
      if (auto e = initialize(*c, inputs, trace); !e.empty()) return failed(point + ": " + e);
      if (auto e = step(*c, inputs, kStepSize, trace); !e.empty()) return failed(point + ": " + e);
      const std::string input = nameOf(info, inputs.refs[j]);
      progress("setReal('" + input + "') between steps " + point + ", then getReal(outputs)");
      if (auto e = callError(*c, "setReal('" + input + "')", c->setReal(&inputs.refs[j], 1, &moved.values[j]));
          !e.empty())
        return failed(point + ": " + e);
      if (auto e = record(*c, trace.times.back(), Status::ok, trace); !e.empty()) return failed(point + ": " + e);
      const auto& before = trace.outputs[trace.outputs.size() - 2];
      const auto& after = trace.outputs.back();
      for (std::size_t i = 0; i < outputs.size(); ++i) {
        const VariableInfo* out = nullptr;
        for (const auto& v : info.variables)
          if (v.valueRef == outputs[i]) out = &v;
        const auto& deps = out->dependsOn;
        if (std::find(deps.begin(), deps.end(), inputs.refs[j]) != deps.end()) continue;
        ++independent;
        if (std::memcmp(&before[i], &after[i], sizeof(double)) != 0)
          problems.push_back("output '" + out->name + "' changed from " + str(before[i]) + " to " + str(after[i]) +
                             " when only input '" + input + "' was set (" + str(inputs.values[j]) + " -> " +
                             str(moved.values[j]) + ", " + point + "), but it declares no dependency on it");
      }
    }
  }
  if (!problems.empty()) return failed(joinProblems(problems));
  return passed(std::to_string(independent / 2) +
                " output/input pairs declared without feedthrough: none moved, at the start values or with every "
                "input moved");
}

}  // namespace mechsim::conformance
