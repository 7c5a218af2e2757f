#pragma once
// Runs a shell command and captures what it prints, for tests of command-line programs.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace mechsim::test {

struct CommandResult {
  int exitCode;        // -1 if the command did not exit normally
  std::string output;  // stdout and stderr together
};

// `command` is shell text; its stderr is captured with its stdout.
inline CommandResult runCommand(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return {-1, "popen failed"};
  std::string output;
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

}  // namespace mechsim::test
