#include "csv_fields.hpp"

namespace mechsim::host {

std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool inQuotes = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (inQuotes && c == '"' && k + 1 < line.size() && line[k + 1] == '"') fields.back() += line[++k];
    else if (c == '"') inQuotes = !inQuotes;
    else if (c == ',' && !inQuotes) fields.emplace_back();
    else fields.back() += c;
  }
  return fields;
}

}  // namespace mechsim::host
