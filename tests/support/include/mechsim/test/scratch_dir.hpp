#pragma once
// A fresh, empty folder per test under the system's temporary folder:
// <tmp>/<group>-<build>/<suite>.<test>, where <build> tells the test programs of two build folders
// apart (a hash of the folder of the running program), so that two builds' tests may run at once.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <sstream>
#include <string>

namespace mechsim::test {

inline std::filesystem::path scratchDir(const std::string& group) {
  std::error_code ec;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::ostringstream build;
  build << std::hex << (std::hash<std::string>{}(program.parent_path().string()) & 0xffffffu);
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / (group + "-" + build.str()) /
                                    (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace mechsim::test
