#include "mechsim/host/plot.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "csv_fields.hpp"
#include "mechsim/host/error.hpp"

namespace mechsim::host {

namespace {

// A gnuplot single-quoted string: a quote is written twice.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

// Text safe in a file name: letters, digits, "." and "-" are kept, anything else becomes "_".
std::string fileSafe(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ? c : '_';
  return out.empty() ? "1" : out;
}

}  // namespace

std::vector<PlotColumn> readResultColumns(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw HostError("results file '" + csv.string() + "' cannot be opened");
  std::string header;
  std::getline(in, header);
  const std::vector<std::string> labels = csvFields(header);
  if (labels.front() != "time [s]")
    throw HostError(csv.string() + ":1: not a mechsim results file (the first column must be 'time [s]')");
  std::vector<PlotColumn> columns;
  for (std::size_t index = 2; index <= labels.size(); ++index) {
    const std::string& field = labels[index - 1];
    const auto open = field.rfind(" [");
    if (open == std::string::npos || field.back() != ']')
      throw HostError(csv.string() + ":1: column " + std::to_string(index) + " '" + field +
                      "' is not of the form 'comp.var [unit]'");
    columns.push_back({index, field.substr(0, open), field.substr(open + 2, field.size() - open - 3)});
  }
  if (columns.empty()) throw HostError(csv.string() + ": no data columns to plot");
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> fields = csvFields(line);
    for (std::size_t k = 0; k < columns.size() && k + 1 < fields.size(); ++k) {
      const char* text = fields[k + 1].c_str();
      char* end = nullptr;
      const double x = std::strtod(text, &end);
      // An Enumeration's item name or a String is not a number to plot.
      columns[k].hasFiniteValue = columns[k].hasFiniteValue || (end != text && *end == '\0' && std::isfinite(x));
    }
  }
  return columns;
}

std::vector<PlotFigure> planFigures(const std::vector<PlotColumn>& columns, const std::filesystem::path& csv,
                                    const std::filesystem::path& outDir) {
  std::vector<PlotFigure> figures;
  for (const auto& c : columns) {
    if (!c.hasFiniteValue) continue;
    const std::string component = c.name.substr(0, c.name.find('.'));
    auto it = figures.begin();
    while (it != figures.end() && !(it->component == component && it->unit == c.unit)) ++it;
    if (it == figures.end()) {
      const std::string file = csv.stem().string() + "_" + fileSafe(component) + "_" + fileSafe(c.unit) + ".png";
      figures.push_back({component, c.unit, {}, outDir / file});
      it = figures.end() - 1;
    }
    it->columns.push_back(c);
  }
  return figures;
}

std::string gnuplotScript(const std::filesystem::path& csv, const std::vector<PlotFigure>& figures) {
  std::ostringstream s;
  s << "set datafile separator ','\n"
    << "set terminal pngcairo size 1000,600 noenhanced\n"
    << "set grid\nset key outside right top\nset xlabel 'time [s]'\n";
  for (const auto& f : figures) {
    s << "set output " << quoted(f.png.string()) << "\n"
      << "set title " << quoted(f.component) << "\n"
      << "set ylabel " << quoted(f.component + " [" + f.unit + "]") << "\n"
      << "plot ";
    for (std::size_t k = 0; k < f.columns.size(); ++k)
      s << (k ? ", \\\n     " : "") << quoted(csv.string()) << " skip 1 using 1:" << f.columns[k].index
        << " with lines title " << quoted(f.columns[k].name);
    s << "\n";
  }
  s << "unset output\n";
  return s.str();
}

}  // namespace mechsim::host
