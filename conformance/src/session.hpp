#pragma once
// One run of checks into a Report: each check in its own process (runIsolated), skipped when a
// prerequisite on the same subject did not pass. Shared by the plugin and the FMU runners.
#include <chrono>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mechsim/conformance/runner.hpp"

namespace mechsim::conformance {

class Session {
 public:
  Session(Report& report, const RunOptions& options, const ResultSink& sink)
      : report_(report), options_(options), sink_(sink) {}

  // Runs `body` unless a prerequisite on `subject` did not pass.
  bool run(const std::string& check, const std::string& subject, const std::vector<std::string>& prerequisites,
           const std::function<Finding()>& body) {
    CheckResult r{check, subject, {}, 0.0};
    for (const auto& p : prerequisites) {
      const auto it = verdicts_.find({p, subject});
      if (it == verdicts_.end() || it->second != Verdict::passed) {
        r.finding = skipped("prerequisite " + p + (it == verdicts_.end() ? " did not run" : " did not pass"));
        break;
      }
    }
    if (r.finding.message.empty()) {
      const auto start = std::chrono::steady_clock::now();
      r.finding = runIsolated(body, options_.isolation);
      r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    verdicts_[{check, subject}] = r.finding.verdict;
    report_.results.push_back(r);
    if (sink_) sink_(r);
    return r.finding.verdict == Verdict::passed;
  }

 private:
  Report& report_;
  const RunOptions& options_;
  const ResultSink& sink_;
  std::map<std::pair<std::string, std::string>, Verdict> verdicts_;
};

}  // namespace mechsim::conformance
