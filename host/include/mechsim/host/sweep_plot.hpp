#pragma once
// Figures of a sweep's results (`mechsim plot RESULTS.h5`), one per metric, over the cases whose
// status is ok and whose metric is finite:
//   - against one parameter x, a line per value of a second parameter `by` (at most kMaxLines values);
//   - as a heat map over x and `by`: an image when the cases form a full grid of the two, else a
//     point per case coloured by the metric (random axes), and the failed cases as black crosses.
//     More than kMaxLines values of `by` give the heat map as well.
// The x axis is logarithmic when every x is positive and they span more than two decades (logspace).
#include <filesystem>
#include <string>
#include <vector>

#include "mechsim/host/plot.hpp"
#include "mechsim/host/sweep_results.hpp"

namespace mechsim::host {

inline constexpr std::size_t kMaxLines = 10;

struct SweepPlotRequest {
  std::vector<std::string> metrics;  // empty: every metric
  std::string x;                     // empty: the first parameter
  std::string by;                    // empty: the first other parameter, if any
  bool heatmap = false;
};

struct SweepFigure {
  std::string metric;
  std::string script;  // the gnuplot commands of this figure, its data inline
  std::filesystem::path image;
};

struct SweepPlot {
  std::vector<SweepFigure> figures;
  std::size_t casesLeftOut = 0;           // cases whose status is not ok
  std::vector<std::string> emptyMetrics;  // metrics without a finite value in an ok case: not drawn
};

// Throws HostError naming an unknown metric or parameter (and the known ones), or a heat map asked
// for without a second parameter.
SweepPlot planSweepPlot(const SweepTable& table, const SweepPlotRequest& request, const std::filesystem::path& results,
                        const std::filesystem::path& outDir);

}  // namespace mechsim::host
