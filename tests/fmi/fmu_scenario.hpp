#pragma once
// A scenario rewritten with some components replaced by FMUs of their kinds (round-trip test and
// fmi_import_bench). FMUs have no ports, so connections and records are written as the scalar
// variables the native diagram resolved them to, in the same order (hence the same exchange plan).
// A named parameter set stays one: the FMU's `parameter_set` is an Enumeration of the set names.
#include <cstdio>
#include <functional>
#include <sstream>
#include <string>

#include "mechsim/host/diagram.hpp"
#include "mechsim/host/plugin_loader.hpp"
#include "mechsim/host/scenario.hpp"
#include "mechsim/host/variable_lookup.hpp"

namespace mechsim::fmi::test {

inline std::string exactNumber(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

// `fmuFile(c)`: the FMU file to use for component c (relative to the new scenario file), or "" to
// keep its native kind.
inline std::string withFmus(const host::Scenario& s, const host::PluginRegistry& plugins,
                            const std::function<std::string(const host::ComponentSpec&)>& fmuFile) {
  const host::Diagram native = host::Diagram::build(s, plugins);
  const auto& in = native.instances();
  auto name = [&](std::size_t instance, ValueRef ref) {
    return in[instance].name + "." + host::findVariable(in[instance].component->info(), ref)->name;
  };
  std::ostringstream y;
  const host::Experiment& e = s.experiment;
  y << "experiment: {start: " << exactNumber(e.start) << ", stop: " << exactNumber(e.stop)
    << ", step: " << exactNumber(e.step) << ", tolerance: " << exactNumber(e.tolerance) << "}\ncomponents:\n";
  for (const auto& c : s.components) {
    const std::string file = fmuFile(c);
    y << "  - name: " << c.name << "\n";
    if (file.empty()) y << "    kind: " << c.kind << "\n";
    else y << "    kind: fmu\n    file: " << file << "\n";
    if (c.parameterSet) y << "    parameter_set: " << *c.parameterSet << "\n";
    y << "    parameters:\n";
    for (const auto& p : c.parameters)
      y << "      \"" << p.name << (p.fromDegrees ? "_deg" : "") << "\": \"" << p.text << "\"\n";
    if (c.parameters.empty()) y << "      {}\n";
  }
  y << "connections:\n";
  for (const auto& l : native.links())
    y << "  - \"" << name(l.fromInstance, l.fromRef) << " -> " << name(l.toInstance, l.toRef) << "\"\n";
  y << "record:\n";
  for (const auto& r : native.recorded()) y << "  - \"" << name(r.instance, r.ref) << "\"\n";
  return y.str();
}

}  // namespace mechsim::fmi::test
