#pragma once
// Helpers for the host tests: a scratch folder, scenario files written from strings, the fixture
// plugin registry, running the `mechsim` binary, and an in-memory result sink.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mechsim/host/master.hpp"
#include "mechsim/host/plugin_loader.hpp"
#include "mechsim/host/result_sink.hpp"
#include "mechsim/test/scratch_dir.hpp"
#include "mechsim/test/shell_command.hpp"

namespace mechsim::host::test {

namespace fs = std::filesystem;

inline const fs::path kFixtureDir = MECHSIM_HOST_FIXTURE_DIR;
inline const fs::path kBrokenDir = MECHSIM_HOST_BROKEN_DIR;
inline const fs::path kCrashingDir = MECHSIM_HOST_CRASHING_DIR;  // plugins that crash the process loading them
inline const fs::path kHangingDir = MECHSIM_HOST_HANGING_DIR;    // a plugin whose loading never ends
inline const fs::path kFixturePlugin = kFixtureDir / "libmechsim_host_fixture.so";

// A fresh folder per test, named after it.
inline fs::path scratchDir() { return mechsim::test::scratchDir("mechsim_host_tests"); }

inline fs::path writeFile(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

inline std::string readFile(const fs::path& file) {
  std::stringstream s;
  s << std::ifstream(file).rdbuf();
  return s.str();
}

inline std::vector<std::string> readLines(const fs::path& file) {
  std::vector<std::string> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

inline const PluginRegistry& fixturePlugins() {
  static const PluginRegistry registry({kFixtureDir});
  return registry;
}

using mechsim::test::CommandResult;

// Runs `mechsim ARGS` through the shell (ARGS is shell text), capturing stdout and stderr.
inline CommandResult runMechsim(const std::string& args, const std::string& env = "") {
  return mechsim::test::runCommand(env + " '" + std::string(MECHSIM_BINARY) + "' " + args);
}

// Runs on `threads` threads in every step (not only where the master finds that it pays), so tests
// of thread-count independence exercise the parallel path.
inline RunOptions onThreads(unsigned threads) {
  RunOptions options;
  options.threads = threads;
  options.adaptive = false;
  return options;
}

// Keeps every row in memory.
class MemorySink : public ResultSink {
 public:
  void begin(const std::vector<std::string>& labels) override { labels_ = labels; }
  void row(double time, const std::vector<double>& values) override {
    times.push_back(time);
    rows.push_back(values);
  }
  // Column of `label` (e.g. "g.y0 [m]").
  std::size_t column(const std::string& label) const {
    for (std::size_t i = 0; i < labels_.size(); ++i)
      if (labels_[i] == label) return i;
    ADD_FAILURE() << "no column '" << label << "'";
    return 0;
  }
  const std::vector<std::string>& labels() const { return labels_; }
  std::vector<double> times;
  std::vector<std::vector<double>> rows;

 private:
  std::vector<std::string> labels_;
};

}  // namespace mechsim::host::test
