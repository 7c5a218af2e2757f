#include "warning_log.hpp"

namespace mechsim::cli {

void WarningLog::add(const host::RunWarning& w) {
  const std::size_t seen = ++occurrences_[{w.component, w.message}];
  if (verbosity_ == Verbosity::verbose || (verbosity_ == Verbosity::normal && seen == 1))
    out_ << "mechsim run: warning: " << w.text << (verbosity_ == Verbosity::normal ? " (further occurrences are counted, not printed)" : "") << "\n";
}

std::string WarningLog::summary() const {
  std::map<std::string, std::pair<std::size_t, std::size_t>> perComponent;  // -> (occurrences, distinct)
  std::size_t total = 0;
  for (const auto& [key, count] : occurrences_) {
    auto& c = perComponent[key.first];
    c.first += count;
    ++c.second;
    total += count;
  }
  if (total == 0) return "no warnings";
  std::string text = std::to_string(total) + (total == 1 ? " warning:" : " warnings:");
  bool first = true;
  for (const auto& [component, counts] : perComponent) {
    text += std::string(first ? " " : ", ") + component + " " + std::to_string(counts.first);
    if (counts.second < counts.first) text += " (" + std::to_string(counts.second) + " distinct)";
    first = false;
  }
  return text;
}

}  // namespace mechsim::cli
