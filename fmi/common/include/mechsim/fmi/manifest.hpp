#pragma once
// The FMU manifest: what the generic FMU binary needs to find its component. export-fmu writes it to
// resources/mechsim/fmu.txt; the binary reads it at instantiation. One entry per line:
//   kind rus6.plant
//   library libsundials_ida.so.6      (bundled dependencies, in load order: dependencies first)
//   plugin libmechsim_rus6.so
//   parameter 12 f 0x1.8p+0           (export-time parameter values: value reference, then f and a hex
//   parameter 40 i 1                   float (Float64), i and a whole number (Int64, Enumeration),
//   parameter 41 b true                b and true/false (Boolean) or s and the text to the end of the
//   parameter 42 s some text           line (String; no line breaks))
// File names are relative to resources/mechsim/.
#include <string>
#include <utility>
#include <vector>

#include "mechsim/variable.hpp"

namespace mechsim::fmi {

inline constexpr const char* kManifestFolder = "mechsim";
inline constexpr const char* kManifestFile = "fmu.txt";

struct ParameterValue {
  ValueRef valueRef = 0;
  Value value = 0.0;
};

struct FmuManifest {
  std::string kind;
  std::string plugin;
  std::vector<std::string> libraries;
  std::vector<ParameterValue> parameters;
};

std::string formatManifest(const FmuManifest& manifest);
// Throws std::runtime_error naming the line that is wrong.
FmuManifest parseManifest(const std::string& text);

}  // namespace mechsim::fmi
