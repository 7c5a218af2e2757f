#pragma once
// Figures of a results CSV, drawn by gnuplot: one PNG per (component, unit) group of columns, with
// time on the x axis and the unit on the y axis. This file only plans the figures and writes the
// gnuplot script; the CLI runs gnuplot.
#include <filesystem>
#include <string>
#include <vector>

namespace mechsim::host {

struct PlotColumn {
  std::size_t index;  // 1-based CSV column (gnuplot's numbering); time is column 1
  std::string name;   // "comp.var"
  std::string unit;
  bool hasFiniteValue = false;  // false if every row is NaN (e.g. an output undefined throughout)
};

struct PlotFigure {
  std::string component;
  std::string unit;
  std::vector<PlotColumn> columns;
  std::filesystem::path png;
};

// The data columns of a results CSV written by CsvWriter; throws HostError if it is not one.
std::vector<PlotColumn> readResultColumns(const std::filesystem::path& csv);
// One figure per component and unit, in the order of first appearance; PNGs are named
// <csv stem>_<component>_<unit>.png in `outDir`. Columns without a finite value are left out
// (gnuplot refuses a plot with no points); a figure left with no column is not drawn.
std::vector<PlotFigure> planFigures(const std::vector<PlotColumn>& columns, const std::filesystem::path& csv,
                                    const std::filesystem::path& outDir);
std::string gnuplotScript(const std::filesystem::path& csv, const std::vector<PlotFigure>& figures);

}  // namespace mechsim::host
