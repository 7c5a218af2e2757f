#pragma once
// The FMU manifest: what the generic FMU binary needs to find its component. export-fmu writes it to
// resources/mechsim/fmu.txt; the binary reads it at instantiation. One entry per line:
//   kind rus6.plant
//   library libsundials_ida.so.6      (bundled dependencies, in load order: dependencies first)
//   plugin libmechsim_rus6.so
//   parameter 12 0x1.8p+0             (export-time parameter values, value reference and hex float)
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
  double value = 0.0;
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
