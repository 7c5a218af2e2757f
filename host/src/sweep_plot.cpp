#include "mechsim/host/sweep_plot.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "gnuplot_text.hpp"
#include "mechsim/host/error.hpp"

namespace mechsim::host {

namespace {

std::string list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

std::size_t indexOf(const std::vector<std::string>& names, const std::string& name, const char* what) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw HostError(std::string("the sweep has no ") + what + " '" + name + "' (" + what + "s: " + list(names) + ")");
  return static_cast<std::size_t>(it - names.begin());
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

struct Point {
  double x, by, value;
};

// "max_abs id.tau (study.yaml:12)" -> "max_abs id.tau": where it is defined is not for a figure.
std::string definition(const std::string& text) {
  const auto open = text.rfind(" (");
  return open == std::string::npos ? text : text.substr(0, open);
}

bool logarithmic(const std::vector<Point>& points) {
  double low = INFINITY, high = 0.0;
  for (const auto& p : points) {
    if (p.x <= 0.0) return false;
    low = std::min(low, p.x);
    high = std::max(high, p.x);
  }
  return high > 100.0 * low;
}

// Every (x, by) pair once and every x with every by: the cases are a grid of the two parameters.
bool fullGrid(const std::vector<Point>& points) {
  std::set<double> xs, bys;
  std::set<std::pair<double, double>> pairs;
  for (const auto& p : points) {
    xs.insert(p.x);
    bys.insert(p.by);
    pairs.insert({p.x, p.by});
  }
  return pairs.size() == points.size() && pairs.size() == xs.size() * bys.size() && xs.size() > 1 && bys.size() > 1;
}

// `failed`: the (x, by) of the failed cases, drawn as black crosses (where the study ran out of room).
std::string heatmapScript(std::vector<Point> points, const std::vector<Point>& failed, const std::string& x,
                          const std::string& by, const std::string& metric) {
  std::ostringstream s;
  const bool grid = fullGrid(points);
  std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.by != b.by ? a.by < b.by : a.x < b.x; });
  s << "$data << EOD\n";
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (grid && k > 0 && points[k].by != points[k - 1].by) s << "\n";  // a scan line per value of `by`
    s << number(points[k].x) << " " << number(points[k].by) << " " << number(points[k].value) << "\n";
  }
  s << "EOD\nset xlabel " << gnuplot::quoted(x) << "\nset ylabel " << gnuplot::quoted(by) << "\nset cblabel " << gnuplot::quoted(metric)
    << "\nset palette rgb 33,13,10\n";
  if (!failed.empty()) {
    s << "$failed << EOD\n";
    for (const auto& p : failed) s << number(p.x) << " " << number(p.by) << "\n";
    s << "EOD\n";
  }
  // An image cell per case; scattered cases are points in the same colours.
  s << "plot $data using 1:2:3 " << (grid ? "with image" : "with points pt 7 ps 1.5 palette") << " notitle";
  if (!failed.empty()) s << ", \\\n     $failed using 1:2 with points pt 2 ps 1.5 lc rgb 'black' title 'failed'";
  s << "\n";
  return s.str();
}

std::string linesScript(std::vector<Point> points, const std::string& x, const std::string& by, const std::string& metric) {
  std::ostringstream s;
  std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.by != b.by ? a.by < b.by : a.x < b.x; });
  std::vector<double> series;
  s << "$data << EOD\n";
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (series.empty() || points[k].by != series.back()) {
      if (!series.empty()) s << "\n\n";  // gnuplot's `index` counts blocks split by two blank lines
      series.push_back(points[k].by);
    }
    s << number(points[k].x) << " " << number(points[k].value) << "\n";
  }
  s << "EOD\nset xlabel " << gnuplot::quoted(x) << "\nset ylabel " << gnuplot::quoted(metric) << "\nplot ";
  for (std::size_t k = 0; k < series.size(); ++k)
    s << (k ? ", \\\n     " : "") << "$data index " << k << " using 1:2 with linespoints pt 7 title "
      << gnuplot::quoted(by.empty() ? metric : by + " = " + number(series[k]));
  s << "\n";
  return s.str();
}

}  // namespace

SweepPlot planSweepPlot(const SweepTable& table, const SweepPlotRequest& request, const std::filesystem::path& results,
                        const std::filesystem::path& outDir) {
  if (table.parameters.empty()) throw HostError(results.string() + ": the sweep varies no parameter; nothing to plot against");
  const std::vector<std::string> metrics = request.metrics.empty() ? table.metrics : request.metrics;
  if (metrics.empty()) throw HostError(results.string() + ": the sweep has no metric to plot");
  const std::string x = request.x.empty() ? table.parameters.front() : request.x;
  const std::size_t xi = indexOf(table.parameters, x, "parameter");
  std::string by = request.by;
  if (by.empty())
    for (const auto& p : table.parameters)
      if (p != x) {
        by = p;
        break;
      }
  if (by == x) throw HostError("--by names the parameter on the x axis, '" + x + "'; choose another");
  if (request.heatmap && by.empty())
    throw HostError("a heat map needs two parameters; the sweep varies only '" + x + "'");
  const std::size_t byi = by.empty() ? 0 : indexOf(table.parameters, by, "parameter");

  SweepPlot plot;
  plot.casesLeftOut = static_cast<std::size_t>(std::count_if(table.status.begin(), table.status.end(),
                                                             [](const std::string& s) { return s != "ok"; }));
  for (const auto& metric : metrics) {
    const std::size_t mi = indexOf(table.metrics, metric, "metric");
    std::vector<Point> points, failed;
    std::set<double> byValues;
    for (std::size_t c = 0; c < table.status.size(); ++c) {
      const double value = table.metricValues[mi][c];
      const double b = by.empty() ? 0.0 : table.parameterValues[byi][c];
      if (table.status[c] == "failed") failed.push_back({table.parameterValues[xi][c], b, NAN});
      if (table.status[c] != "ok" || !std::isfinite(value)) continue;
      points.push_back({table.parameterValues[xi][c], b, value});
      byValues.insert(b);
    }
    if (points.empty()) {
      plot.emptyMetrics.push_back(metric);
      continue;
    }
    const bool heatmap = request.heatmap || byValues.size() > kMaxLines;
    std::ostringstream s;
    const std::string image = results.stem().string() + "_" + gnuplot::fileSafe(metric) + ".png";
    const std::string title = metric + (table.metricDefinitions[mi].empty() ? "" : " = " + definition(table.metricDefinitions[mi]));
    s << gnuplot::terminal(600) << "set output " << gnuplot::quoted((outDir / image).string()) << "\n"
      << "set title " << gnuplot::quoted(title) << "\nset grid\nset key outside right top\n"
      << (logarithmic(points) ? "set logscale x\n" : "unset logscale x\n")
      << (heatmap ? heatmapScript(points, failed, x, by, metric) : linesScript(points, x, by, metric)) << "unset output\n";
    plot.figures.push_back({metric, s.str(), outDir / image});
  }
  return plot;
}

}  // namespace mechsim::host
