#pragma once
// Variable metadata of a component, as FMI 3.0 ModelDescription defines it (Float64 only).
#include <cstdint>
#include <string>
#include <vector>

namespace mechsim {

using ValueRef = std::uint32_t;

enum class Causality { parameter, input, output, local };
enum class Variability { fixed, tunable, continuous };
// How the start value is to be read (FMI `initial`): exact = the value is used as given; calculated =
// the component computes it during initialisation (start is then only a placeholder).
enum class Initial { exact, calculated };

struct VariableInfo {
  ValueRef valueRef = 0;
  std::string name;  // e.g. "leg3.theta5", "platform.x"
  Causality causality = Causality::local;
  Variability variability = Variability::continuous;
  Initial initial = Initial::exact;
  std::string unit;  // SI symbol: "m", "rad", "s", "kg", "N", "N.m", "m/s", "rad/s", "1" for none
  double start = 0.0;
  std::string description;
  // Outputs only: the inputs this output depends on at the same instant (direct feedthrough, FMI
  // ModelStructure). Empty means the output depends on state only.
  std::vector<ValueRef> dependsOn;
};

// Locals named "solver.<counter>" are a component's cumulative integrator counters (steps,
// jacobian_evaluations, ...; see plugins/sdk solver_statistics.hpp). The host prints them per
// communication step in its run summary.
inline constexpr const char* kSolverStatisticsPrefix = "solver.";

inline const char* toString(Causality c) noexcept {
  switch (c) {
    case Causality::parameter: return "parameter";
    case Causality::input: return "input";
    case Causality::output: return "output";
    case Causality::local: return "local";
  }
  return "?";
}

inline const char* toString(Variability v) noexcept {
  switch (v) {
    case Variability::fixed: return "fixed";
    case Variability::tunable: return "tunable";
    case Variability::continuous: return "continuous";
  }
  return "?";
}

inline const char* toString(Initial i) noexcept { return i == Initial::exact ? "exact" : "calculated"; }

}  // namespace mechsim
