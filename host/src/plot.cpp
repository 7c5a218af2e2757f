#include "mechsim/host/plot.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "csv_fields.hpp"
#include "gnuplot_text.hpp"
#include "mechsim/host/error.hpp"

namespace mechsim::host {

namespace {

constexpr int kTitleHeight = 60;
constexpr int kPanelHeight = 280;

// RFC 4648 base64, for an image inlined as a data: URL.
std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t k = 0; k < bytes.size(); k += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - k);
    unsigned v = 0;
    for (std::size_t j = 0; j < 3; ++j) v = v << 8 | (j < n ? static_cast<unsigned char>(bytes[k + j]) : 0u);
    for (std::size_t j = 0; j < 4; ++j) out += j <= n ? digits[(v >> (18 - 6 * j)) & 63u] : '=';
  }
  return out;
}

std::string htmlText(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
  return out;
}

std::string componentOf(const std::string& variable) { return variable.substr(0, variable.find('.')); }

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

std::vector<PlotFigure> planFigures(const std::vector<PlotColumn>& columns, const PortOfVariable& ports,
                                    const std::filesystem::path& csv, const std::filesystem::path& outDir) {
  std::vector<PlotFigure> figures;
  std::set<std::string> images;
  for (const auto& c : columns) {
    if (!c.hasFiniteValue) continue;
    const auto port = ports.find(c.name);
    const std::string title = port != ports.end() ? port->second : componentOf(c.name) + " [" + c.unit + "]";
    auto figure = figures.begin();
    while (figure != figures.end() && figure->title != title) ++figure;
    if (figure == figures.end()) {
      // <stem>_<comp>_<port>, or <stem>_<comp>_<unit>; a second figure of the same name gets _2.
      const std::string what = port != ports.end() ? port->second.substr(port->second.find('.') + 1) : c.unit;
      const std::string base = csv.stem().string() + "_" + gnuplot::fileSafe(componentOf(c.name)) + "_" + gnuplot::fileSafe(what);
      std::string stem = base;
      for (int n = 2; images.count(stem); ++n) stem = base + "_" + std::to_string(n);
      images.insert(stem);
      figures.push_back({title, {}, outDir / (stem + ".png")});
      figure = std::prev(figures.end());
    }
    auto panel = figure->panels.begin();
    while (panel != figure->panels.end() && panel->unit != c.unit) ++panel;
    if (panel == figure->panels.end()) {
      figure->panels.push_back({c.unit, {}});
      panel = std::prev(figure->panels.end());
    }
    panel->columns.push_back(c);
  }
  return figures;
}

std::string gnuplotScript(const std::filesystem::path& csv, const std::vector<PlotFigure>& figures) {
  std::ostringstream s;
  s << "set datafile separator ','\n"
    << "set grid\nset key outside right top\nset xlabel 'time [s]'\n"
    // The panels of a figure share their time axis: the same margins whatever their keys' widths,
    // and a line at the range's end is not hidden by the frame.
    << "set lmargin at screen 0.09\nset rmargin at screen 0.72\nset offsets graph 0, 0, 0.05, 0.05\n";
  for (const auto& f : figures) {
    const int panels = static_cast<int>(f.panels.size());
    s << gnuplot::terminal(kTitleHeight + kPanelHeight * panels)
      << "set output " << gnuplot::quoted(f.image.string()) << "\n"
      << "set multiplot layout " << panels << ",1 title " << gnuplot::quoted(f.title) << "\n";
    for (const auto& p : f.panels) {
      s << "set ylabel " << gnuplot::quoted("[" + p.unit + "]") << "\nplot ";
      for (std::size_t k = 0; k < p.columns.size(); ++k)
        s << (k ? ", \\\n     " : "") << gnuplot::quoted(csv.string()) << " skip 1 using 1:" << p.columns[k].index
          << " with lines title " << gnuplot::quoted(p.columns[k].name);
      s << "\n";
    }
    s << "unset multiplot\n";
  }
  s << "unset output\n";
  return s.str();
}

std::string plotPage(const std::string& title, const std::vector<PageFigure>& figures) {
  std::ostringstream page;
  page << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << htmlText(title)
       << "</title>\n<style>body{font-family:sans-serif;margin:1em 2em;max-width:1100px}"
          "img{width:100%;height:auto;border:1px solid #ddd}nav a{margin-right:1em}</style>\n</head>\n<body>\n<h1>"
       << htmlText(title) << "</h1>\n<nav>";
  for (std::size_t k = 0; k < figures.size(); ++k)
    page << "<a href=\"#figure" << k << "\">" << htmlText(figures[k].title) << "</a>";
  page << "</nav>\n";
  for (std::size_t k = 0; k < figures.size(); ++k) {
    std::ifstream in(figures[k].image, std::ios::binary);
    const std::string png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (png.empty()) throw HostError("figure '" + figures[k].image.string() + "' is empty or cannot be read");
    page << "<h2 id=\"figure" << k << "\">" << htmlText(figures[k].title) << "</h2>\n<img alt=\""
         << htmlText(figures[k].title) << "\" src=\"data:image/png;base64," << base64(png) << "\">\n";
  }
  page << "</body>\n</html>\n";
  return page.str();
}

}  // namespace mechsim::host
