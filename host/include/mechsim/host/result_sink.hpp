#pragma once
// Where the master puts recorded rows: a CSV file (CsvWriter) or anything else (tests keep them).
#include <string>
#include <vector>

#include "mechsim/variable.hpp"

namespace mechsim::host {

class ResultSink {
 public:
  virtual ~ResultSink() = default;
  // Called once before the first row; labels are "comp.var [unit]" (time excluded).
  virtual void begin(const std::vector<std::string>& labels) = 0;
  // Called before begin with the variable of each column, for sinks that write an Enumeration's item
  // names (a row holds its value as a number, as it does Int64 and Boolean values).
  virtual void columns(const std::vector<const VariableInfo*>& /*variables*/) {}
  virtual void row(double time, const std::vector<double>& values) = 0;
  // A row of a run that records String variables: `texts[k]` is column k's value where column k is
  // a String (its entry in `values` is NaN), empty elsewhere. Sinks that keep numbers only take the
  // default, which drops the texts.
  virtual void rowWithTexts(double time, const std::vector<double>& values, const std::vector<std::string>& /*texts*/) {
    row(time, values);
  }
};

// Keeps nothing: for benchmarks that time the run, not the recording.
class DiscardSink final : public ResultSink {
 public:
  void begin(const std::vector<std::string>&) override {}
  void row(double, const std::vector<double>&) override {}
};

}  // namespace mechsim::host
