#pragma once
// The metrics of a sweep case (host/README.md "Parameter studies"), from the recorded time series
// t_0 < ... < t_n of a variable x:
//   max, min, max_abs   over the samples x(t_k);
//   final               x(t_n);
//   integral            the trapezoidal rule, sum of (t_k+1 - t_k) (x_k + x_k+1) / 2;
//   mean                integral / (t_n - t_0);
//   rms                 sqrt(integral of x^2 / (t_n - t_0)), x^2 by the same trapezoidal rule.
// A port (several elements) is reduced over its elements after each element's metric: max, max_abs
// and rms by the largest, min by the smallest, mean by the mean, integral by the sum, final by the
// final value of largest magnitude (its sign kept). A NaN sample makes the metric NaN.
#include <vector>

#include "mechsim/host/result_sink.hpp"
#include "mechsim/host/sweep.hpp"

namespace mechsim::host {

// `elements`: one series per element (a variable: one), each with a value per time.
double metricValue(MetricKind kind, const std::vector<double>& time, const std::vector<std::vector<double>>& elements);

// Keeps every recorded row, column by column.
class SeriesSink final : public ResultSink {
 public:
  void begin(const std::vector<std::string>& labels) override {
    labels_ = labels;
    columns_.assign(labels.size(), {});
  }
  void row(double time, const std::vector<double>& values) override {
    time_.push_back(time);
    for (std::size_t k = 0; k < values.size(); ++k) columns_[k].push_back(values[k]);
  }
  const std::vector<std::string>& labels() const noexcept { return labels_; }
  const std::vector<double>& time() const noexcept { return time_; }
  const std::vector<std::vector<double>>& values() const noexcept { return columns_; }  // per label

 private:
  std::vector<std::string> labels_;
  std::vector<double> time_;
  std::vector<std::vector<double>> columns_;
};

}  // namespace mechsim::host
