#pragma once
// Small text helpers for check messages.
#include <sstream>
#include <string>
#include <vector>

namespace mechsim::conformance {

// The first `limit` problems joined with "; ", and how many more there were.
inline std::string joinProblems(const std::vector<std::string>& problems, std::size_t limit = 6) {
  std::string out;
  for (std::size_t i = 0; i < problems.size() && i < limit; ++i) out += (i ? "; " : "") + problems[i];
  if (problems.size() > limit) out += "; and " + std::to_string(problems.size() - limit) + " more";
  return out;
}

template <class T>
std::string str(const T& value) {
  std::ostringstream os;
  os.precision(10);
  os << value;
  return os.str();
}

}  // namespace mechsim::conformance
