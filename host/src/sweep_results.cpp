#include "mechsim/host/sweep_results.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "hdf5_file.hpp"
#include "mechsim/host/error.hpp"

namespace mechsim::host {

namespace {

const char* kRecordFormat = "mechsim sweep case 1";
const char* kResultsFormat = "mechsim sweep results 1";

// "comp.var [unit]" -> {"comp.var", "unit"}.
std::pair<std::string, std::string> splitLabel(const std::string& label) {
  const auto open = label.rfind(" [");
  if (open == std::string::npos || label.back() != ']') return {label, ""};
  return {label.substr(0, open), label.substr(open + 2, label.size() - open - 3)};
}

// HDF5 link names may not hold '/' (the path separator) nor be ".".
std::string linkName(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (c == '/') c = '_';
  return out == "." ? "_" : out;
}

std::string caseGroup(std::size_t id) {
  char name[32];
  std::snprintf(name, sizeof name, "case_%06zu", id);
  return name;
}

// A CSV field: quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// The `cases` table as an HDF5 compound dataset, one row per case.
void writeCasesTable(hid_t file, const Sweep& sweep, const std::vector<CaseRecord>& rows, const std::filesystem::path& path) {
  const std::vector<std::string> parameters = sweepParameters(sweep);
  const h5::Handle text = h5::stringType();
  struct Field {
    std::string name;
    hid_t type;
    std::size_t offset;
  };
  std::vector<Field> fields;
  std::size_t size = 0;
  auto add = [&](const std::string& name, hid_t type, std::size_t bytes) {
    fields.push_back({name, type, size});
    size += bytes;
  };
  add("case", H5T_NATIVE_INT64, sizeof(std::int64_t));
  for (const auto& p : parameters) add(p, H5T_NATIVE_DOUBLE, sizeof(double));
  add("status", text.get(), sizeof(char*));
  add("message", text.get(), sizeof(char*));
  add("wall_time", H5T_NATIVE_DOUBLE, sizeof(double));
  for (const auto& m : sweep.metrics) add(m.name, H5T_NATIVE_DOUBLE, sizeof(double));
  const h5::Handle type(h5::check(H5Tcreate(H5T_COMPOUND, size), path, "the cases row type"), &H5Tclose);
  for (const auto& f : fields) h5::check(H5Tinsert(type.get(), f.name.c_str(), f.offset, f.type), path, "column '" + f.name + "'");

  std::vector<unsigned char> data(size * rows.size());
  auto put = [&](std::size_t row, std::size_t field, const void* value, std::size_t bytes) {
    std::memcpy(data.data() + row * size + fields[field].offset, value, bytes);
  };
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const CaseRecord& c = rows[r];
    std::size_t f = 0;
    const auto id = static_cast<std::int64_t>(c.id);
    put(r, f++, &id, sizeof id);
    for (double v : c.values) put(r, f++, &v, sizeof v);
    const char* status = toString(c.status);
    const char* message = c.message.c_str();
    put(r, f++, &status, sizeof status);
    put(r, f++, &message, sizeof message);
    put(r, f++, &c.wallTime, sizeof c.wallTime);
    for (std::size_t m = 0; m < sweep.metrics.size(); ++m) {
      const double v = m < c.metrics.size() ? c.metrics[m] : std::numeric_limits<double>::quiet_NaN();
      put(r, f++, &v, sizeof v);
    }
  }
  const hsize_t n = rows.size();
  const h5::Handle space(h5::check(H5Screate_simple(1, &n, nullptr), path, "a dataspace"), &H5Sclose);
  const h5::Handle d(h5::check(H5Dcreate2(file, "cases", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                               path, "creating dataset 'cases'"),
                     &H5Dclose);
  if (n > 0) h5::check(H5Dwrite(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), path, "writing 'cases'");
  for (const auto& m : sweep.metrics)
    h5::writeStringAttribute(d.get(), "metric " + m.name, std::string(toString(m.kind)) + " " + m.target + " (" + m.where + ")", path);
}

}  // namespace

std::filesystem::path caseRecordFolder(const std::filesystem::path& output) { return output.string() + ".cases"; }

std::filesystem::path caseRecordFile(const std::filesystem::path& output, const std::string& hash) {
  return caseRecordFolder(output) / (hash + ".h5");
}

void writeCaseRecord(const std::filesystem::path& file, const CaseRecord& record) {
  const std::filesystem::path temporary = file.string() + ".tmp" + std::to_string(::getpid());
  try {
    const h5::Handle f = h5::createFile(temporary);
    const hid_t root = f.get();
    h5::writeStringAttribute(root, "format", kRecordFormat, temporary);
    h5::writeStringAttribute(root, "hash", record.hash, temporary);
    h5::writeDoubleAttribute(root, "case", static_cast<double>(record.id), temporary);
    h5::writeStringAttribute(root, "status", toString(record.status), temporary);
    h5::writeStringAttribute(root, "message", record.message, temporary);
    h5::writeDoubleAttribute(root, "wall_time", record.wallTime, temporary);
    h5::writeDoubles(root, "parameters", record.values, "", temporary);
    h5::writeDoubles(root, "metrics", record.metrics, "", temporary);
    if (!record.series.time().empty()) {
      const h5::Handle g = h5::createGroup(root, "series", temporary);
      h5::writeDoubles(g.get(), "time", record.series.time(), "s", temporary);
      std::set<std::string> written;  // a variable recorded twice (in two record entries) is kept once
      for (std::size_t k = 0; k < record.series.labels().size(); ++k) {
        const auto [name, unit] = splitLabel(record.series.labels()[k]);
        if (written.insert(linkName(name)).second)
          h5::writeDoubles(g.get(), linkName(name), record.series.values()[k], unit, temporary);
      }
    }
  } catch (const HostError&) {
    std::error_code ec;
    std::filesystem::remove(temporary, ec);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) throw HostError("case record '" + file.string() + "': " + ec.message());
}

std::optional<CaseRecord> readCaseRecord(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
  try {
    const h5::Handle f = h5::openFile(file);
    const hid_t root = f.get();
    if (h5::readStringAttribute(root, "format", file) != kRecordFormat) return std::nullopt;
    CaseRecord r;
    r.hash = h5::readStringAttribute(root, "hash", file);
    r.id = static_cast<std::size_t>(h5::readDoubleAttribute(root, "case", file));
    const std::string status = h5::readStringAttribute(root, "status", file);
    r.status = status == "ok" ? CaseStatus::ok : status == "failed" ? CaseStatus::failed : CaseStatus::missing;
    r.message = h5::readStringAttribute(root, "message", file);
    r.wallTime = h5::readDoubleAttribute(root, "wall_time", file);
    r.values = h5::readDoubles(root, "parameters", file);
    r.metrics = h5::readDoubles(root, "metrics", file);
    return r;
  } catch (const HostError&) {
    return std::nullopt;  // unreadable: the case runs again
  }
}

std::vector<CaseRecord> writeSweepResults(const std::filesystem::path& output, const Sweep& sweep, const SweepBase& base,
                                          const std::vector<SweepCase>& cases) {
  std::vector<CaseRecord> rows;
  std::vector<std::filesystem::path> recordFiles;
  for (const auto& c : cases) {
    const std::string hash = caseHash(sweep, base, c);
    const std::filesystem::path file = caseRecordFile(output, hash);
    std::optional<CaseRecord> r = readCaseRecord(file);
    if (!r || r->hash != hash || r->metrics.size() != sweep.metrics.size()) {
      r = CaseRecord{};
      r->status = CaseStatus::missing;
      r->message = "no result yet (run the sweep again to complete it)";
      r->metrics.assign(sweep.metrics.size(), std::numeric_limits<double>::quiet_NaN());
    }
    r->id = c.id;
    r->hash = hash;
    r->values = c.values;
    rows.push_back(std::move(*r));
    recordFiles.push_back(file);
  }
  const std::filesystem::path temporary = output.string() + ".tmp" + std::to_string(::getpid());
  try {
    const h5::Handle f = h5::createFile(temporary);
    const hid_t root = f.get();
    h5::writeStringAttribute(root, "format", kResultsFormat, temporary);
    h5::writeStringAttribute(root, "sweep_file", sweep.file.string(), temporary);
    h5::writeStringAttribute(root, "scenario_file", sweep.scenario.string(), temporary);
    h5::writeText(root, "sweep_text", sweep.text, temporary);
    h5::writeText(root, "scenario_text", base.text, temporary);
    writeCasesTable(root, sweep, rows, temporary);
    if (sweep.keep == Keep::all) {
      const h5::Handle series = h5::createGroup(root, "series", temporary);
      for (std::size_t k = 0; k < rows.size(); ++k) {
        if (rows[k].status != CaseStatus::ok) continue;
        const h5::Handle from = h5::openFile(recordFiles[k]);
        h5::check(H5Ocopy(from.get(), "series", series.get(), caseGroup(rows[k].id).c_str(), H5P_DEFAULT, H5P_DEFAULT),
                  temporary, "copying the series of case " + std::to_string(rows[k].id) + " from " + recordFiles[k].string());
      }
    }
  } catch (const HostError&) {
    std::error_code ec;
    std::filesystem::remove(temporary, ec);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(temporary, output, ec);
  if (ec) throw HostError("results file '" + output.string() + "': " + ec.message());
  return rows;
}

void writeSummaryCsv(const std::filesystem::path& file, const Sweep& sweep, const std::vector<CaseRecord>& rows) {
  std::ofstream out(file);
  if (!out) throw HostError("summary file '" + file.string() + "' cannot be created");
  out.precision(17);
  out << "case";
  for (const auto& p : sweepParameters(sweep)) out << "," << csvField(p);
  out << ",status,message,wall_time [s]";
  for (const auto& m : sweep.metrics) out << "," << m.name;
  out << "\n";
  for (const auto& r : rows) {
    out << r.id;
    for (double v : r.values) out << "," << v;
    out << "," << toString(r.status) << "," << csvField(r.message) << "," << r.wallTime;
    for (double v : r.metrics) out << "," << v;
    out << "\n";
  }
  if (!out.flush()) throw HostError("summary file '" + file.string() + "': write failed");
}


namespace {

// One column of the compound dataset `cases`, read through a memory type holding only that member.
template <class T>
std::vector<T> readColumn(hid_t cases, const std::string& name, hid_t memberType, std::size_t rows,
                          const std::filesystem::path& file) {
  std::vector<T> values(rows);
  const h5::Handle type(h5::check(H5Tcreate(H5T_COMPOUND, sizeof(T)), file, "a column type"), &H5Tclose);
  h5::check(H5Tinsert(type.get(), name.c_str(), 0, memberType), file, "column '" + name + "'");
  if (rows > 0) h5::check(H5Dread(cases, type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), file, "reading column '" + name + "' of 'cases'");
  return values;
}

}  // namespace

bool isHdf5File(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char signature[8] = {};
  return in.read(signature, sizeof signature) && std::memcmp(signature, "\x89HDF\r\n\x1a\n", sizeof signature) == 0;
}

SweepTable readSweepTable(const std::filesystem::path& results) {
  const h5::Handle f = h5::openFile(results);
  if (H5Aexists(f.get(), "format") <= 0 || h5::readStringAttribute(f.get(), "format", results) != kResultsFormat)
    throw HostError(results.string() + ": not a mechsim sweep results file (no attribute format = '" +
                    kResultsFormat + "' at /)");
  const h5::Handle cases(h5::check(H5Dopen2(f.get(), "cases", H5P_DEFAULT), results, "opening dataset 'cases'"), &H5Dclose);
  const h5::Handle type(h5::check(H5Dget_type(cases.get()), results, "the type of 'cases'"), &H5Tclose);
  const h5::Handle space(h5::check(H5Dget_space(cases.get()), results, "the dataspace of 'cases'"), &H5Sclose);
  const auto rows = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get()));
  std::vector<std::string> members;
  for (int k = 0, n = H5Tget_nmembers(type.get()); k < n; ++k) {
    char* name = H5Tget_member_name(type.get(), static_cast<unsigned>(k));
    members.emplace_back(name ? name : "");
    H5free_memory(name);
  }
  // The layout writeCasesTable writes: case, the parameters, status, message, wall_time, the metrics.
  const auto status = std::find(members.begin(), members.end(), "status");
  const auto wallTime = std::find(members.begin(), members.end(), "wall_time");
  if (members.empty() || members.front() != "case" || status == members.end() || wallTime == members.end() || wallTime < status)
    throw HostError(results.string() + ": dataset 'cases' does not have the columns case, ..., status, message, wall_time, ...");
  SweepTable t;
  t.parameters.assign(members.begin() + 1, status);
  t.metrics.assign(wallTime + 1, members.end());
  for (const auto& p : t.parameters) t.parameterValues.push_back(readColumn<double>(cases.get(), p, H5T_NATIVE_DOUBLE, rows, results));
  for (const auto& m : t.metrics) {
    t.metricValues.push_back(readColumn<double>(cases.get(), m, H5T_NATIVE_DOUBLE, rows, results));
    const std::string attribute = "metric " + m;
    t.metricDefinitions.push_back(H5Aexists(cases.get(), attribute.c_str()) > 0
                                      ? h5::readStringAttribute(cases.get(), attribute, results) : "");
  }
  const h5::Handle text = h5::stringType();
  std::vector<char*> statuses = readColumn<char*>(cases.get(), "status", text.get(), rows, results);
  for (char*& s : statuses) {
    t.status.emplace_back(s ? s : "");
    H5free_memory(s);
  }
  return t;
}

}  // namespace mechsim::host
