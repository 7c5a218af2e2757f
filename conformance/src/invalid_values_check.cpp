// component.invalid_values: non-finite and absurd values are refused, never turned into garbage; so
// are values of the wrong type and Enumeration values that are none of the items.
#include <algorithm>
#include <cstdint>
#include <limits>

#include "component_harness.hpp"
#include "mechsim/conformance/component_checks.hpp"
#include "mechsim/conformance/isolation.hpp"
#include "text.hpp"

namespace mechsim::conformance {

namespace {

constexpr double kNonFinite[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                                 -std::numeric_limits<double>::infinity()};
// Values no mechanism parameter should take silently: a zero (lengths, masses, durations) and
// magnitudes far beyond any physical quantity in SI units.
constexpr double kAbsurd[] = {0.0, -1e30, 1e30};
constexpr int kAbsurdSteps = 3;

void expectRefused(Component& c, ValueRef ref, double value, const std::string& when, std::vector<std::string>& problems) {
  const std::string call = "setReal('" + nameOf(c.info(), ref) + "' = " + str(value) + ") " + when;
  progress(call);
  const Status s = c.setReal(&ref, 1, &value);
  if (succeeded(s)) problems.push_back(call + " returned " + toString(s) + " instead of an error");
  else if (c.lastMessage().empty()) problems.push_back(call + " was refused without a message");
}

// Runs an instance whose parameter `ref` was set to `value`: some call must fail, or every output
// must stay finite. "" if so.
std::string absurdRun(const ComponentFactory& make, ValueRef ref, double value) {
  auto c = make();
  const std::string what = "parameter '" + nameOf(c->info(), ref) + "' = " + str(value);
  progress("setReal(" + what + ") and a short run");
  if (!succeeded(c->setReal(&ref, 1, &value))) return {};
  const Stimulus inputs = startInputs(c->info());
  Trace trace;
  if (!initialize(*c, inputs, trace).empty()) return {};
  for (int k = 0; k < kAbsurdSteps; ++k)
    if (!step(*c, inputs, kStepSize, trace).empty()) return {};
  if (auto e = firstNonFinite(c->info(), trace); !e.empty()) return what + " was accepted and gave non-finite " + e;
  return {};
}

// A Float64 through setInt64, and for an Enumeration a value past its largest item.
void expectTypeRefused(Component& c, const VariableInfo& v, std::vector<std::string>& problems) {
  const double x = 0.0;
  const Status asReal = v.type == VariableType::float64 ? Status::error : c.setReal(&v.valueRef, 1, &x);
  if (succeeded(asReal)) problems.push_back("setReal of " + std::string(toString(v.type)) + " '" + v.name + "' was accepted");
  if (v.type != VariableType::enumeration) return;
  std::int64_t past = v.items.front().value;
  for (const auto& item : v.items) past = std::max(past, item.value);
  ++past;
  const std::string call = "setInt64('" + v.name + "' = " + std::to_string(past) + ", no item)";
  progress(call);
  if (succeeded(c.setInt64(&v.valueRef, 1, &past))) problems.push_back(call + " was accepted");
  else if (c.lastMessage().empty()) problems.push_back(call + " was refused without a message");
}

}  // namespace

Finding checkInvalidValues(const ComponentFactory& make) {
  std::vector<std::string> problems;
  auto fresh = make();
  const ComponentInfo& info = fresh->info();
  std::vector<ValueRef> parameters;
  for (const auto& v : info.variables) {
    if (v.causality != Causality::parameter) continue;
    if (v.type == VariableType::float64) parameters.push_back(v.valueRef);
    else expectTypeRefused(*fresh, v, problems);
  }
  for (ValueRef p : parameters)
    for (double x : kNonFinite) expectRefused(*fresh, p, x, "on a fresh instance", problems);

  const Stimulus inputs = startInputs(info);
  if (!inputs.refs.empty()) {
    auto c = make();
    Trace trace;
    if (auto e = initialize(*c, inputs, trace); !e.empty()) return failed(e);
    for (ValueRef i : inputs.refs)
      for (double x : kNonFinite) expectRefused(*c, i, x, "while stepping", problems);
    if (auto e = step(*c, inputs, kStepSize, trace); !e.empty())
      problems.push_back("after the refused inputs, " + e);
  }

  for (ValueRef p : parameters)
    for (double x : kAbsurd)
      if (auto e = absurdRun(make, p, x); !e.empty()) problems.push_back(e);

  if (!problems.empty()) return failed(joinProblems(problems));
  return passed("NaN/±Inf refused for " + std::to_string(parameters.size()) + " Float64 parameters and " +
                std::to_string(inputs.refs.size()) + " inputs; 0 and ±1e30 parameters refused or harmless; "
                "other-typed parameters refuse setReal, Enumerations a value that is no item");
}

}  // namespace mechsim::conformance
