#pragma once
// The warnings of a run as `mechsim run` reports them: each distinct warning (component and
// message) printed once, when it first occurs, and counted; --verbose prints every occurrence,
// --quiet none. The summary gives the count per component.
#include <cstddef>
#include <map>
#include <ostream>
#include <string>
#include <utility>

#include "mechsim/host/master.hpp"

namespace mechsim::cli {

enum class Verbosity { quiet, normal, verbose };

class WarningLog {
 public:
  WarningLog(std::ostream& out, Verbosity verbosity) : out_(out), verbosity_(verbosity) {}
  void add(const host::RunWarning& w);
  // "no warnings", or e.g. "3 warnings: plant 2 (1 distinct), id 1".
  std::string summary() const;

 private:
  std::ostream& out_;
  Verbosity verbosity_;
  std::map<std::pair<std::string, std::string>, std::size_t> occurrences_;  // (component, message) -> count
};

}  // namespace mechsim::cli
