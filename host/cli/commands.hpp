#pragma once
// The `mechsim` commands. Each takes the arguments after its name and returns the exit code:
// 0 success, 1 failure (scenario, plugin, run or plot error), 2 usage error.
#include <string>
#include <vector>

namespace mechsim::cli {

int runCommand(const std::vector<std::string>& args);
int listCommand(const std::vector<std::string>& args);
int describeCommand(const std::vector<std::string>& args);
int plotCommand(const std::vector<std::string>& args);
int animateCommand(const std::vector<std::string>& args);
int conformanceCommand(const std::vector<std::string>& args);
int exportFmuCommand(const std::vector<std::string>& args);
int sweepCommand(const std::vector<std::string>& args);

}  // namespace mechsim::cli
