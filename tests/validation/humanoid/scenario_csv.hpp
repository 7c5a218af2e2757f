#pragma once
// Runs a scenario through the mechsim program and reads its CSV results by column name.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace mechsim::test {

struct Results {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    ADD_FAILURE() << "no column '" << name << "'";
    return 0;
  }
  std::vector<double> values(const std::string& name) const {
    const std::size_t c = column(name);
    std::vector<double> v;
    for (const auto& r : rows) v.push_back(r[c]);
    return v;
  }
};

inline Results readCsv(const std::filesystem::path& file) {
  Results r;
  std::ifstream in(file);
  std::string line, field;
  std::getline(in, line);
  std::stringstream h(line);
  while (std::getline(h, field, ',')) r.header.push_back(field);
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::vector<double> row;
    while (std::getline(s, field, ',')) row.push_back(std::strtod(field.c_str(), nullptr));
    r.rows.push_back(row);
  }
  return r;
}

// `mechsim <arguments>` in `dir`, output to dir/log.txt; returns the exit code.
inline int runMechsim(const std::filesystem::path& dir, const std::string& arguments) {
  std::filesystem::create_directories(dir);
  const std::string cmd = "cd '" + dir.string() + "' && '" MECHSIM_BINARY "' " + arguments + " > log.txt 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

inline std::string log(const std::filesystem::path& dir) {
  std::ifstream in(dir / "log.txt");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace mechsim::test
