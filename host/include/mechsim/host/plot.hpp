#pragma once
// Figures of a results CSV, drawn by gnuplot. One figure per port of a component, with one panel per
// unit of its elements (a pose port: position in m above, angles in rad below, time along both); a
// recorded variable that belongs to no port is drawn with its component's other such variables of
// the same unit. Which variables form a port comes from the components of the run's scenario; without
// it every column is grouped by component and unit. This file plans the figures and writes the gnuplot
// script and the HTML page; the CLI runs gnuplot.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace mechsim::host {

struct PlotColumn {
  std::size_t index;  // 1-based CSV column (gnuplot's numbering); time is column 1
  std::string name;   // "comp.var"
  std::string unit;
  bool hasFiniteValue = false;  // false if every row is NaN (e.g. an output undefined throughout)
};

struct PlotPanel {
  std::string unit;
  std::vector<PlotColumn> columns;
};

struct PlotFigure {
  std::string title;  // "comp.port", or "comp [unit]" for variables outside any port
  std::vector<PlotPanel> panels;
  std::filesystem::path image;
};

// "comp.var" -> "comp.port" for every output or input that is an element of a port (its first port).
using PortOfVariable = std::map<std::string, std::string>;

// The data columns of a results CSV written by CsvWriter; throws HostError if it is not one.
std::vector<PlotColumn> readResultColumns(const std::filesystem::path& csv);
// The figures in the order of their first column; images are named <csv stem>_<comp>_<port>.png
// (or <csv stem>_<comp>_<unit>.png) in `outDir`. Columns without a finite value are left out
// (gnuplot refuses a plot with no points); a figure left with no column is not drawn.
std::vector<PlotFigure> planFigures(const std::vector<PlotColumn>& columns, const PortOfVariable& ports,
                                    const std::filesystem::path& csv, const std::filesystem::path& outDir);
std::string gnuplotScript(const std::filesystem::path& csv, const std::vector<PlotFigure>& figures);

struct PageFigure {
  std::string title;
  std::filesystem::path image;  // a PNG file
};

// One self-contained HTML page: a heading and the image of every figure, read from its file and
// inlined (a PNG's size does not grow with the rows drawn), with a list of links to them at the top.
// Throws HostError naming an image that cannot be read.
std::string plotPage(const std::string& title, const std::vector<PageFigure>& figures);

}  // namespace mechsim::host
