#include "mechsim/host/result_table.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "csv_fields.hpp"
#include "mechsim/host/error.hpp"

namespace mechsim::host {

namespace {

// The data columns' labels "comp.var [unit]".
std::vector<std::string> headerLabels(std::ifstream& in, const std::filesystem::path& csv) {
  std::string header;
  std::getline(in, header);
  std::vector<std::string> labels = csvFields(header);
  if (labels.front() != "time [s]")
    throw HostError(csv.string() + ":1: not a mechsim results file (the first column must be 'time [s]')");
  labels.erase(labels.begin());
  return labels;
}

std::string nameOf(const std::string& label) { return label.substr(0, label.rfind(" [")); }

std::string unitOf(const std::string& label) {
  const auto open = label.rfind(" [");
  return open == std::string::npos || label.back() != ']' ? "" : label.substr(open + 2, label.size() - open - 3);
}

double number(const std::string& text) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' ? x : NAN;
}

}  // namespace

std::vector<std::string> resultColumnNames(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw HostError("results file '" + csv.string() + "' cannot be opened");
  std::vector<std::string> names;
  for (const auto& l : headerLabels(in, csv)) names.push_back(nameOf(l));
  return names;
}

ResultTable readResultTable(const std::filesystem::path& csv, const std::vector<std::string>& names) {
  std::ifstream in(csv);
  if (!in) throw HostError("results file '" + csv.string() + "' cannot be opened");
  const std::vector<std::string> header = headerLabels(in, csv);
  ResultTable t;
  t.names = names;
  std::vector<std::size_t> index;
  for (const std::string& n : names) {
    std::size_t k = 0;
    while (k < header.size() && nameOf(header[k]) != n) ++k;
    if (k == header.size()) throw HostError(csv.string() + ": no column '" + n + "'");
    index.push_back(k + 1);
    t.units.push_back(unitOf(header[k]));
  }
  t.columns.resize(names.size());
  std::size_t lineNumber = 1;
  for (std::string line; std::getline(in, line);) {
    ++lineNumber;
    const std::vector<std::string> fields = csvFields(line);
    if (fields.size() != header.size() + 1)
      throw HostError(csv.string() + ":" + std::to_string(lineNumber) + ": " + std::to_string(fields.size()) +
                      " fields, the header has " + std::to_string(header.size() + 1));
    t.time.push_back(number(fields[0]));
    for (std::size_t k = 0; k < index.size(); ++k) t.columns[k].push_back(number(fields[index[k]]));
  }
  return t;
}

}  // namespace mechsim::host
