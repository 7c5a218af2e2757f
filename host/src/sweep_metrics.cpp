#include "mechsim/host/sweep_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mechsim/host/error.hpp"

namespace mechsim::host {

namespace {

double trapezoid(const std::vector<double>& t, const std::vector<double>& x, bool squared) {
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const double a = squared ? x[k] * x[k] : x[k], b = squared ? x[k + 1] * x[k + 1] : x[k + 1];
    sum += (t[k + 1] - t[k]) * (a + b) / 2.0;
  }
  return sum;
}

double elementMetric(MetricKind kind, const std::vector<double>& t, const std::vector<double>& x) {
  switch (kind) {
    case MetricKind::max: return *std::max_element(x.begin(), x.end());
    case MetricKind::min: return *std::min_element(x.begin(), x.end());
    case MetricKind::max_abs: {
      double m = 0.0;
      for (double v : x) m = std::max(m, std::abs(v));
      return m;
    }
    case MetricKind::final: return x.back();
    case MetricKind::integral: return trapezoid(t, x, false);
    case MetricKind::mean: return trapezoid(t, x, false) / (t.back() - t.front());
    case MetricKind::rms: return std::sqrt(trapezoid(t, x, true) / (t.back() - t.front()));
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

double metricValue(MetricKind kind, const std::vector<double>& time, const std::vector<std::vector<double>>& elements) {
  if (time.size() < 2) throw HostError("a metric needs at least two recorded times, got " + std::to_string(time.size()));
  if (elements.empty()) throw HostError("a metric needs at least one recorded element");
  std::vector<double> values;
  for (const auto& x : elements) {
    if (x.size() != time.size())
      throw HostError("a metric's series has " + std::to_string(x.size()) + " values for " + std::to_string(time.size()) + " times");
    if (std::any_of(x.begin(), x.end(), [](double v) { return std::isnan(v); })) return std::numeric_limits<double>::quiet_NaN();
    values.push_back(elementMetric(kind, time, x));
  }
  switch (kind) {
    case MetricKind::min: return *std::min_element(values.begin(), values.end());
    case MetricKind::mean: {
      double sum = 0.0;
      for (double v : values) sum += v;
      return sum / static_cast<double>(values.size());
    }
    case MetricKind::integral: {
      double sum = 0.0;
      for (double v : values) sum += v;
      return sum;
    }
    case MetricKind::final:
      return *std::max_element(values.begin(), values.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
    case MetricKind::max:
    case MetricKind::max_abs:
    case MetricKind::rms: return *std::max_element(values.begin(), values.end());
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace mechsim::host
