#pragma once
// Results as CSV: header `time [s],comp.var [unit],...`, one row per communication point with
// 17 significant digits (doubles round-trip exactly; Int64 and Boolean values are whole numbers, an
// Enumeration is written as its item's name), each row written by one unbuffered write so
// that a run that fails at t keeps every row before t, and no row is torn.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "mechsim/host/result_sink.hpp"

namespace mechsim::host {

class CsvWriter : public ResultSink {
 public:
  // Throws HostError if the file cannot be created.
  explicit CsvWriter(const std::filesystem::path& file);
  ~CsvWriter() override;
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void columns(const std::vector<const VariableInfo*>& variables) override { variables_ = variables; }
  void begin(const std::vector<std::string>& labels) override;
  void row(double time, const std::vector<double>& values) override;

 private:
  void check();

  std::filesystem::path path_;
  std::FILE* file_;
  std::string line_;  // the row being formatted
  std::vector<const VariableInfo*> variables_;  // per column, if columns() was called
};

}  // namespace mechsim::host
