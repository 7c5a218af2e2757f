// component.step_honoured: doStep advances by the h it is given. From the same start, one step of 2h
// ends where two steps of h do, to within the accuracy asked of the component, and not where one
// step of h does (a component that always advances a fixed internal amount fails one or the other).
// Each run is a fresh instance, so a component with a fixed step size is checked too.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "component_harness.hpp"
#include "mechsim/conformance/component_checks.hpp"
#include "text.hpp"

namespace mechsim::conformance {

namespace {

// Allowed |y(2h) - y(h, h)| / max(1, |y|), in multiples of the tolerance given to enterInitialization
// (kTolerance). An integrator under error control keeps each internal step's local error near the
// tolerance; the two runs take different internal steps over 2 ms, and their errors add up.
constexpr double kAgreement = 1e3;

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Whether the continuous Float64 outputs (`at`, indices into a row) are bit-identical in rows a, b.
// Only those are compared: discrete outputs such as a step counter count calls, not time.
bool identical(const std::vector<double>& a, const std::vector<double>& b, const std::vector<std::size_t>& at) {
  for (std::size_t i : at)
    if (!same(a[i], b[i])) return false;
  return true;
}

// One operating point: "" or why the step size is not honoured there; *worst is the largest
// relative difference found.
std::string compareStepSizes(const ComponentFactory& make, const Stimulus& inputs, double& worst) {
  const ComponentInfo info = make()->info();
  const double h = kStepSize;
  Trace once, twice;  // rows: t0, t0 + 2h / t0, t0 + h, t0 + 2h
  {
    auto c = make();
    if (auto e = initialize(*c, inputs, once); !e.empty()) return e;
    if (auto e = step(*c, inputs, 2 * h, once); !e.empty()) return "one step of 2h: " + e;
  }
  {
    auto c = make();
    if (auto e = initialize(*c, inputs, twice); !e.empty()) return e;
    for (int k = 0; k < 2; ++k)
      if (auto e = step(*c, inputs, h, twice); !e.empty()) return "two steps of h: " + e;
  }
  const auto& single = once.outputs[1];
  const auto& halfway = twice.outputs[1];
  const auto& doubled = twice.outputs[2];
  const auto outputs = refsWith(info, Causality::output);
  std::vector<std::size_t> continuous;
  for (std::size_t i = 0; i < outputs.size(); ++i)
    for (const auto& v : info.variables)
      if (v.valueRef == outputs[i] && v.type == VariableType::float64 && v.variability == Variability::continuous)
        continuous.push_back(i);
  if (!identical(halfway, twice.outputs[0], continuous) && identical(single, halfway, continuous))
    return "doStep(" + str(kStartTime) + ", " + str(2 * h) + ") ends bit for bit where doStep(" + str(kStartTime) +
           ", " + str(h) + ") does, though the continuous outputs move over h: the step size is ignored";

  const double allowed = kAgreement * kTolerance;
  for (std::size_t i : continuous) {
    const double a = single[i], b = doubled[i];
    if (std::isnan(a) && std::isnan(b)) continue;  // undefined in both (a documented singular output)
    const double e = std::abs(a - b) / std::max({1.0, std::abs(a), std::abs(b)});
    if (!(e <= allowed))
      return "output '" + nameOf(info, outputs[i]) + "' at t = " + str(kStartTime + 2 * h) + " s is " + str(a) +
             " after one step of " + str(2 * h) + " s but " + str(b) + " after two steps of " + str(h) +
             " s: relative difference " + str(e) + " > " + str(allowed) + " (" + str(kAgreement) +
             " x the tolerance " + str(kTolerance) + ")";
    worst = std::max(worst, e);
  }
  return {};
}

}  // namespace

Finding checkStepHonoured(const ComponentFactory& make) {
  const Stimulus start = startInputs(make()->info());
  double worst = 0.0;
  if (auto e = compareStepSizes(make, start, worst); !e.empty()) return failed("at the start values: " + e);
  // Moved inputs too: a component at rest with its start values (no force, input = state) would not
  // show a step that ignores h.
  if (auto e = compareStepSizes(make, perturbedInputs(start), worst); !e.empty())
    return failed("with every input moved: " + e);
  return passed("one step of " + str(2 * kStepSize) + " s agrees with two of " + str(kStepSize) + " s to " +
                str(worst) + " relative (allowed " + str(kAgreement * kTolerance) +
                "), at the start values and with every input moved");
}

}  // namespace mechsim::conformance
