#pragma once
// Variable metadata of a component, as FMI 3.0 ModelDescription defines it: Float64, Int64, Boolean,
// String and Enumeration variables.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace mechsim {

using ValueRef = std::uint32_t;

enum class Causality { parameter, input, output, local };
enum class Variability { fixed, tunable, continuous };
// How the start value is to be read (FMI `initial`): exact = the value is used as given; calculated =
// the component computes it during initialisation (start is then only a placeholder).
enum class Initial { exact, calculated };

// The FMI 3.0 types a variable can have. An Enumeration's value is an Int64, the value of one of its
// named items (FMI 3.0 §2.4.7.4); it is read and written with getInt64/setInt64.
enum class VariableType { float64, int64, boolean, string, enumeration };

struct EnumerationItem {
  std::string name;  // e.g. "thesis"
  std::int64_t value = 0;
  std::string description;
};

// One value of a variable, in the alternative its type uses: double (Float64), std::int64_t (Int64 and
// Enumeration), bool (Boolean), std::string (String).
using Value = std::variant<double, std::int64_t, bool, std::string>;

struct VariableInfo {
  ValueRef valueRef = 0;
  std::string name;  // e.g. "leg3.theta5", "platform.x"
  Causality causality = Causality::local;
  Variability variability = Variability::continuous;
  Initial initial = Initial::exact;
  std::string unit;  // SI symbol: "m", "rad", "s", "kg", "N", "N.m", "m/s", "rad/s", "1" for none
  Value start = 0.0;  // in the alternative of `type`
  std::string description;
  // Outputs only: the inputs this output depends on at the same instant (direct feedthrough, FMI
  // ModelStructure). Empty means the output depends on state only.
  std::vector<ValueRef> dependsOn;
  VariableType type = VariableType::float64;
  std::vector<EnumerationItem> items;  // Enumeration only: its items, in declaration order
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

inline const char* toString(VariableType t) noexcept {
  switch (t) {
    case VariableType::float64: return "Float64";
    case VariableType::int64: return "Int64";
    case VariableType::boolean: return "Boolean";
    case VariableType::string: return "String";
    case VariableType::enumeration: return "Enumeration";
  }
  return "?";
}

inline const char* toString(Initial i) noexcept { return i == Initial::exact ? "exact" : "calculated"; }

}  // namespace mechsim
