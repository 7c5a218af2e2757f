#pragma once
// Where a sweep's results go (layout in host/README.md "Sweep results"). Each finished case leaves a
// record file <hash>.h5 in the record folder (<output>.cases/): the unit of resume and of the work
// a process or Slurm task hands back. The results file merges them: the `cases` table, the base
// scenario and sweep file texts, and with keep: all one group of time series per case.
#include <filesystem>
#include <optional>
#include <vector>

#include "mechsim/host/sweep.hpp"
#include "mechsim/host/sweep_case.hpp"

namespace mechsim::host {

std::filesystem::path caseRecordFolder(const std::filesystem::path& output);
std::filesystem::path caseRecordFile(const std::filesystem::path& output, const std::string& hash);

// Written to a temporary name and renamed, so that a record file that exists is complete.
void writeCaseRecord(const std::filesystem::path& file, const CaseRecord& record);
// The record without its series; nothing if the file does not exist or cannot be read.
std::optional<CaseRecord> readCaseRecord(const std::filesystem::path& file);

// One row per case: its record, or status missing. Throws HostError if the file cannot be written.
std::vector<CaseRecord> writeSweepResults(const std::filesystem::path& output, const Sweep& sweep, const SweepBase& base,
                                          const std::vector<SweepCase>& cases);
// The cases table as CSV: case, the parameters, status, message, wall_time [s], the metrics.
void writeSummaryCsv(const std::filesystem::path& file, const Sweep& sweep, const std::vector<CaseRecord>& rows);

// The `cases` table of a results file read back, column by column (for `mechsim plot`).
struct SweepTable {
  std::vector<std::string> parameters;               // the varied parameters, in sweep file order
  std::vector<std::string> metrics;
  std::vector<std::string> metricDefinitions;        // "max_abs id.tau (study.yaml:12)", per metric
  std::vector<std::string> status;                   // per case: ok, failed, missing
  std::vector<std::vector<double>> parameterValues;  // [parameter][case]
  std::vector<std::vector<double>> metricValues;     // [metric][case], NaN unless ok
};

// Whether `file` starts with the HDF5 signature.
bool isHdf5File(const std::filesystem::path& file);
// Throws HostError naming the file if it is not a mechsim sweep results file or cannot be read.
SweepTable readSweepTable(const std::filesystem::path& results);

}  // namespace mechsim::host
