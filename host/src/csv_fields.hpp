#pragma once
// The fields of one line of a results CSV: a field in double quotes may hold commas and doubled
// quotes (RFC 4180, as the CSV writer writes String values).
#include <string>
#include <vector>

namespace mechsim::host {

std::vector<std::string> csvFields(const std::string& line);

}  // namespace mechsim::host
