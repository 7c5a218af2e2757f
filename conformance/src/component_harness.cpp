#include "component_harness.hpp"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "mechsim/conformance/isolation.hpp"
#include "mechsim/value.hpp"

namespace mechsim::conformance {

std::vector<ValueRef> refsWith(const ComponentInfo& info, Causality causality) {
  std::vector<ValueRef> refs;
  for (const auto& v : info.variables)
    if (v.causality == causality) refs.push_back(v.valueRef);
  return refs;
}

std::string nameOf(const ComponentInfo& info, ValueRef ref) {
  for (const auto& v : info.variables)
    if (v.valueRef == ref) return v.name;
  return "#" + std::to_string(ref);
}

Stimulus startInputs(const ComponentInfo& info) {
  Stimulus s;
  for (const auto& v : info.variables)
    if (v.causality == Causality::input && v.type == VariableType::float64) {
      s.refs.push_back(v.valueRef);
      s.values.push_back(std::get<double>(v.start));
    }
  return s;
}

namespace {

// FNV-1a over the bytes, cut to the 53 bits a double holds exactly.
double fingerprint(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char byte : text) h = (h ^ byte) * 1099511628211ULL;
  return static_cast<double>(h >> 11);
}

}  // namespace

std::string readNumbers(Component& c, const std::vector<ValueRef>& refs, std::vector<double>& values,
                        std::string* warning) {
  values.assign(refs.size(), 0.0);
  std::vector<ValueRef> reals;
  std::vector<std::size_t> at;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    const VariableInfo* v = nullptr;
    for (const auto& candidate : c.info().variables)
      if (candidate.valueRef == refs[k]) v = &candidate;
    if (v == nullptr || v->type == VariableType::float64) {  // an unknown reference: getReal refuses it
      reals.push_back(refs[k]);
      at.push_back(k);
      continue;
    }
    Value value;
    const Status s = getValue(c, *v, value);
    if (auto e = callError(c, "get('" + v->name + "')", s); !e.empty()) return e;
    if (s == Status::warning && warning) *warning += (warning->empty() ? "" : "; ") + c.lastMessage();
    if (const std::int64_t* n = std::get_if<std::int64_t>(&value)) values[k] = static_cast<double>(*n);
    if (const bool* b = std::get_if<bool>(&value)) values[k] = *b ? 1.0 : 0.0;
    if (const std::string* text = std::get_if<std::string>(&value)) values[k] = fingerprint(*text);
  }
  std::vector<double> row(reals.size());
  const Status s = c.getReal(reals.data(), reals.size(), row.data());
  if (auto e = callError(c, "getReal", s); !e.empty()) return e;
  if (s == Status::warning && warning) *warning += (warning->empty() ? "" : "; ") + c.lastMessage();
  for (std::size_t k = 0; k < reals.size(); ++k) values[at[k]] = row[k];
  return {};
}

Stimulus perturbedInputs(const ComponentInfo& info) { return perturbedInputs(startInputs(info)); }

Stimulus perturbedInputs(Stimulus from) {
  for (double& x : from.values) x += 1e-3 * std::max(1.0, std::abs(x));
  return from;
}

std::string callError(const Component& c, const std::string& call, Status s) {
  if (succeeded(s)) return {};
  return call + " returned " + toString(s) + ": " + c.lastMessage();
}

std::string record(Component& c, double t, Status status, Trace& trace) {
  std::string warning = status == Status::warning ? c.lastMessage() : std::string();
  const auto outs = refsWith(c.info(), Causality::output);
  std::vector<double> row;
  if (auto e = readNumbers(c, outs, row, &warning); !e.empty()) return "reading the outputs: " + e;
  trace.times.push_back(t);
  trace.outputs.push_back(std::move(row));
  trace.warnings.push_back(warning);
  return {};
}

bool warnedAbout(const Trace& trace, std::size_t row, const std::string& name) {
  const auto partOfName = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.'; };
  for (std::size_t k = 0; k <= row && k < trace.warnings.size(); ++k) {
    const std::string& m = trace.warnings[k];
    for (auto at = m.find(name); at != std::string::npos; at = m.find(name, at + 1)) {
      const std::size_t end = at + name.size();
      // A trailing '.' ends a sentence, so only a '.' followed by a name character continues one.
      const bool continues = end < m.size() && partOfName(m[end]) &&
                             !(m[end] == '.' && (end + 1 == m.size() || !partOfName(m[end + 1])));
      if ((at == 0 || !partOfName(m[at - 1])) && !continues) return true;
    }
  }
  return false;
}

std::string setInputs(Component& c, const Stimulus& inputs) {
  return callError(c, "setReal(inputs)", c.setReal(inputs.refs.data(), inputs.refs.size(), inputs.values.data()));
}

std::string firstNonFinite(const ComponentInfo& info, const Trace& trace) {
  std::vector<std::string> names;
  for (const auto& v : info.variables)
    if (v.causality == Causality::output) names.push_back(v.name);
  for (std::size_t k = 0; k < trace.outputs.size(); ++k)
    for (std::size_t i = 0; i < names.size(); ++i)
      if (!std::isfinite(trace.outputs[k][i]) && !(std::isnan(trace.outputs[k][i]) && warnedAbout(trace, k, names[i]))) {
        std::ostringstream os;
        os.precision(10);
        os << "output '" << names[i] << "' = " << trace.outputs[k][i] << " at t = " << trace.times[k] << " s";
        return os.str();
      }
  return {};
}

std::string initialize(Component& c, const Stimulus& inputs, Trace& trace) {
  progress("enterInitialization on a fresh instance");
  std::ostringstream call;
  call << "enterInitialization(" << kTolerance << ", " << kStartTime << ", " << kStopTime << ")";
  if (auto e = callError(c, call.str(), c.enterInitialization(kTolerance, kStartTime, kStopTime)); !e.empty())
    return e;
  progress("setReal(inputs) during initialization");
  if (auto e = setInputs(c, inputs); !e.empty()) return e;
  progress("exitInitialization");
  const Status s = c.exitInitialization();
  if (auto e = callError(c, "exitInitialization()", s); !e.empty()) return e;
  return record(c, kStartTime, s, trace);
}

std::string step(Component& c, const Stimulus& inputs, double h, Trace& trace) {
  const double t = trace.times.empty() ? kStartTime : trace.times.back();
  std::ostringstream call;
  call.precision(17);
  call << "doStep(" << t << ", " << h << ")";
  progress(call.str());
  if (auto e = setInputs(c, inputs); !e.empty()) return e;
  const Status s = c.doStep(t, h);
  if (auto e = callError(c, call.str(), s); !e.empty()) return e;
  return record(c, t + h, s, trace);
}

std::string standardRun(Component& c, const Stimulus& inputs, Trace& trace) {
  if (auto e = initialize(c, inputs, trace); !e.empty()) return e;
  for (int k = 0; k < kSteps; ++k)
    if (auto e = step(c, inputs, kStepSize, trace); !e.empty()) return e;
  return {};
}

std::string compareTraces(const ComponentInfo& info, const Trace& a, const Trace& b) {
  std::vector<std::string> names;
  for (const auto& v : info.variables)
    if (v.causality == Causality::output) names.push_back(v.name);
  if (a.outputs.size() != b.outputs.size())
    return "the runs recorded " + std::to_string(a.outputs.size()) + " and " + std::to_string(b.outputs.size()) + " rows";
  for (std::size_t k = 0; k < a.outputs.size(); ++k)
    for (std::size_t i = 0; i < names.size(); ++i) {
      const double x = a.outputs[k][i], y = b.outputs[k][i];
      if (std::memcmp(&x, &y, sizeof x) == 0) continue;
      std::ostringstream os;
      os.precision(17);
      os << "output '" << names[i] << "' at t = " << a.times[k] << " s: " << x << " vs " << y;
      return os.str();
    }
  return {};
}

}  // namespace mechsim::conformance
