// The conformance kit over every in-tree plugin: one test per plugin file and subject, registered at
// start-up from the files in the build's plugin folder (MECHSIM_PLUGIN_DIR overrides it). Run with
// --gtest_filter=libmechsim_rus6.* to check one plugin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "mechsim/conformance/runner.hpp"
#include "mechsim/host/plugin_loader.hpp"

namespace {

namespace fs = std::filesystem;
using namespace mechsim::conformance;

class PluginSubject : public ::testing::Test {
 public:
  PluginSubject(std::string file, RunOptions options) : file_(std::move(file)), options_(std::move(options)) {}

  void TestBody() override {
    const Report r = runPlugin(file_, options_, [](const CheckResult& c) {
      std::cout << toString(c.finding.verdict) << "  " << c.check << " [" << c.subject << "]  " << c.finding.message
                << "\n";
    });
    for (const auto& c : r.results)
      if (c.finding.verdict == Verdict::failed) ADD_FAILURE() << c.check << " [" << c.subject << "]: " << c.finding.message;
  }

 private:
  std::string file_;
  RunOptions options_;
};

// gtest names must not contain '.', which ctest filters treat as the suite separator.
std::string identifier(std::string s) {
  std::replace_if(s.begin(), s.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return s;
}

void registerPlugin(const fs::path& file) {
  const std::string suite = identifier(file.stem().string());
  auto add = [&](const std::string& name, RunOptions options) {
    const std::string path = file.string();
    ::testing::RegisterTest(suite.c_str(), identifier(name).c_str(), nullptr, nullptr, __FILE__, __LINE__,
                            [path, options]() -> ::testing::Test* { return new PluginSubject(path, options); });
  };
  std::shared_ptr<const mechsim::host::Plugin> plugin;
  try {
    plugin = mechsim::host::Plugin::load(file);
  } catch (const std::exception&) {
    RunOptions none;
    none.components = none.mechanism = false;
    add("descriptor", none);  // plugin.descriptor alone reports why it cannot be loaded
    return;
  }
  for (std::uint32_t i = 0; i < plugin->descriptor().kindCount; ++i) {
    RunOptions one;
    one.kinds = {plugin->descriptor().kinds[i].name};
    one.mechanism = false;
    add(one.kinds.front(), one);
  }
  if (plugin->hasMechanism()) {
    RunOptions mechanism;
    mechanism.components = false;
    add("mechanism", mechanism);
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const char* env = std::getenv("MECHSIM_PLUGIN_DIR");
  const fs::path folder = env && *env ? env : MECHSIM_BUILD_PLUGIN_FOLDER;
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.path().extension() == ".so") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) registerPlugin(f);
  if (files.empty()) std::cerr << "conformance_in_tree: no plugins in " << folder << "\n";
  return RUN_ALL_TESTS();
}
