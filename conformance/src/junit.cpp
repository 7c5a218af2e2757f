#include "mechsim/conformance/junit.hpp"

#include <string>

namespace mechsim::conformance {

namespace {

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

void writeJUnit(const std::vector<Report>& reports, std::ostream& out) {
  int tests = 0, failures = 0, skips = 0;
  for (const auto& r : reports) {
    tests += static_cast<int>(r.results.size());
    failures += r.count(Verdict::failed);
    skips += r.count(Verdict::skipped);
  }
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites name=\"mechsim conformance\" tests=\"" << tests << "\" failures=\"" << failures
      << "\" skipped=\"" << skips << "\">\n";
  for (const auto& r : reports) {
    double seconds = 0.0;
    for (const auto& c : r.results) seconds += c.seconds;
    out << "  <testsuite name=\"" << xmlEscape(r.plugin) << "\" tests=\"" << r.results.size() << "\" failures=\""
        << r.count(Verdict::failed) << "\" skipped=\"" << r.count(Verdict::skipped) << "\" time=\"" << seconds << "\">\n";
    for (const auto& c : r.results) {
      out << "    <testcase classname=\"" << xmlEscape(c.subject) << "\" name=\"" << xmlEscape(c.check) << "\" time=\""
          << c.seconds << "\"";
      if (c.finding.verdict == Verdict::passed) {
        out << "/>\n";
        continue;
      }
      out << ">\n";
      if (c.finding.verdict == Verdict::failed)
        out << "      <failure message=\"" << xmlEscape(c.finding.message) << "\"/>\n";
      else
        out << "      <skipped message=\"" << xmlEscape(c.finding.message) << "\"/>\n";
      out << "    </testcase>\n";
    }
    out << "  </testsuite>\n";
  }
  out << "</testsuites>\n";
}

}  // namespace mechsim::conformance
