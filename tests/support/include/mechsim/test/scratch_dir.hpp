#pragma once
// A fresh, empty folder per test under the system's temporary folder: <tmp>/<group>/<suite>.<test>.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace mechsim::test {

inline std::filesystem::path scratchDir(const std::string& group) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / group /
                                    (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace mechsim::test
