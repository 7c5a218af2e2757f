#pragma once
// Columns of a results CSV written by CsvWriter, read by name ("comp.var", the label without its
// unit) for the commands that post-process a run (`mechsim animate`).
#include <filesystem>
#include <string>
#include <vector>

namespace mechsim::host {

struct ResultTable {
  std::vector<double> time;
  std::vector<std::string> names;            // as asked for
  std::vector<std::string> units;            // of each named column
  std::vector<std::vector<double>> columns;  // columns[k][row]; NaN where a field is not a number
};

// Reads the time and the named columns. Throws HostError naming the file and the first name that is
// not a column, or the line of a row with fewer fields than the header.
ResultTable readResultTable(const std::filesystem::path& csv, const std::vector<std::string>& names);
// The names ("comp.var") of every data column.
std::vector<std::string> resultColumnNames(const std::filesystem::path& csv);

}  // namespace mechsim::host
