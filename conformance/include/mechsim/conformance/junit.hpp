#pragma once
// JUnit XML for CI systems: one <testsuite> per report, one <testcase> per check (classname = the
// subject), <failure> and <skipped> with the reason.
#include <ostream>
#include <vector>

#include "mechsim/conformance/result.hpp"

namespace mechsim::conformance {

void writeJUnit(const std::vector<Report>& reports, std::ostream& out);

}  // namespace mechsim::conformance
