#pragma once
// Results as CSV: header `time [s],comp.var [unit],...`, one row per communication point with
// 17 significant digits (doubles round-trip exactly; Int64 and Boolean values are whole numbers, an
// Enumeration is written as its item's name, a String as its text, quoted as RFC 4180 asks where it
// holds a comma, a quote or a line break), each row written by one write(2) call so that a run
// that fails at t keeps every row before t (a kill -9 can still cut a write at a page boundary of
// the file, host/README.md "Results"). A failed write (disk
// full, file-size limit, I/O error) throws HostError naming the file and the row's time, with the
// file cut back to its last complete row.
#include <sys/types.h>

#include <filesystem>
#include <optional>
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
  // String values as RFC 4180 fields: quoted when they hold a comma, a quote or a line break, a
  // quote doubled.
  void rowWithTexts(double time, const std::vector<double>& values, const std::vector<std::string>& texts) override;

 private:
  void format(double time, const std::vector<double>& values, const std::vector<std::string>* texts);
  // One write(2) of the whole text; rowTime names the row in a failure (none: the header).
  void write(const char* data, std::size_t size, std::optional<double> rowTime);

  std::filesystem::path path_;
  int fd_;
  off_t written_ = 0;  // bytes of complete rows (and the header) in the file
  std::string line_;  // the row being formatted
  std::vector<const VariableInfo*> variables_;  // per column, if columns() was called
};

}  // namespace mechsim::host
