#pragma once
// Helpers for the FMU import tests: the hand-written FMUs, rows kept in memory, scenarios written
// from strings, zip archives written from entries (libzip), the build's plugins.
#include <zip.h>

#include <map>
#include <string>
#include <vector>

#include "fmi_test_support.hpp"
#include "mechsim/host/diagram.hpp"
#include "mechsim/host/master.hpp"
#include "mechsim/host/plugin_loader.hpp"
#include "mechsim/host/result_sink.hpp"
#include "mechsim/host/scenario.hpp"

namespace mechsim::fmi::test {

inline fs::path lagGainFmu(int version) { return version == 3 ? MECHSIM_LAG_GAIN_FMU3 : MECHSIM_LAG_GAIN_FMU2; }

class MemorySink final : public host::ResultSink {
 public:
  void begin(const std::vector<std::string>& labels) override { labels_ = labels; }
  void row(double time, const std::vector<double>& values) override {
    times_.push_back(time);
    rows_.push_back(values);
  }
  // The column labelled `label` ("comp.var [unit]").
  std::vector<double> column(const std::string& label) const {
    std::size_t c = 0;
    while (c < labels_.size() && labels_[c] != label) ++c;
    EXPECT_LT(c, labels_.size()) << "no column '" << label << "'";
    std::vector<double> values;
    for (const auto& r : rows_) values.push_back(c < r.size() ? r[c] : 0.0);
    return values;
  }
  const std::vector<double>& times() const { return times_; }

 private:
  std::vector<std::string> labels_;
  std::vector<double> times_;
  std::vector<std::vector<double>> rows_;
};

inline const host::PluginRegistry& plugins() {
  static const host::PluginRegistry registry(host::PluginRegistry::defaultSearchPath());
  return registry;
}

inline fs::path writeText(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

// A zip archive of `entries` (name -> contents).
inline fs::path writeZip(const fs::path& file, const std::map<std::string, std::string>& entries) {
  int code = 0;
  zip_t* z = zip_open(file.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
  EXPECT_NE(z, nullptr) << "cannot create " << file;
  if (z == nullptr) return file;
  for (const auto& [name, data] : entries) {
    zip_source_t* s = zip_source_buffer(z, data.data(), data.size(), 0);
    EXPECT_GE(zip_file_add(z, name.c_str(), s, ZIP_FL_ENC_UTF_8), 0) << name;
  }
  EXPECT_EQ(zip_close(z), 0);
  return file;
}

// The entries of `fmu` as name -> contents.
inline std::map<std::string, std::string> entriesOf(const fs::path& fmu) {
  std::map<std::string, std::string> entries;
  for (const auto& [name, e] : readZip(fmu)) entries[name] = e.data;
  return entries;
}

// `text` with the first `from` replaced by `to` (the test fails if there is none).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not found";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The folders an FMU import left under `tmp`.
inline std::vector<std::string> leftovers(const fs::path& tmp) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(tmp)) names.push_back(e.path().filename().string());
  return names;
}

// Sets TMPDIR for the lifetime of the object (FMUs are unzipped under it).
class TemporaryDirectory {
 public:
  explicit TemporaryDirectory(const fs::path& dir) {
    if (const char* old = std::getenv("TMPDIR")) old_ = old;
    fs::create_directories(dir);
    setenv("TMPDIR", dir.c_str(), 1);
  }
  ~TemporaryDirectory() {
    if (old_.empty()) unsetenv("TMPDIR");
    else setenv("TMPDIR", old_.c_str(), 1);
  }

 private:
  std::string old_;
};

}  // namespace mechsim::fmi::test
