#pragma once
// Results of conformance checks: one CheckResult per (check, subject), collected in a Report.
#include <string>
#include <vector>

namespace mechsim::conformance {

enum class Verdict { passed, failed, skipped };

inline const char* toString(Verdict v) noexcept {
  switch (v) {
    case Verdict::passed: return "PASS";
    case Verdict::failed: return "FAIL";
    case Verdict::skipped: return "SKIP";
  }
  return "?";
}

// What a check found: the verdict and, for a failure or skip, the reason (for a pass, a summary).
struct Finding {
  Verdict verdict = Verdict::passed;
  std::string message;
};

inline Finding passed(std::string summary) { return {Verdict::passed, std::move(summary)}; }
inline Finding failed(std::string reason) { return {Verdict::failed, std::move(reason)}; }
inline Finding skipped(std::string reason) { return {Verdict::skipped, std::move(reason)}; }

struct CheckResult {
  std::string check;    // e.g. "component.lifecycle"
  std::string subject;  // "plugin", a component kind such as "rus6.plant", or "mechanism"
  Finding finding;
  double seconds = 0.0;
};

struct Report {
  std::string plugin;  // the plugin file that was checked
  std::vector<CheckResult> results;

  int count(Verdict v) const {
    int n = 0;
    for (const auto& r : results) n += r.finding.verdict == v;
    return n;
  }
  bool allPassed() const { return count(Verdict::failed) == 0; }
};

}  // namespace mechsim::conformance
