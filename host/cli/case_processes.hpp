#pragma once
// Runs commands as child processes (posix_spawn), at most `jobs` at a time, each with its standard
// output and error in a file of its own. The parent only waits: whatever a child does, including
// crashing, ends that child alone.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace mechsim::cli {

struct ChildProcess {
  std::vector<std::string> argv;  // argv[0] is the program's path
  std::filesystem::path log;      // its stdout and stderr
};

// Calls `finished(index, waitStatus)` in this thread as each child ends (waitpid's status). Throws
// std::runtime_error if a child cannot be started.
void runChildren(const std::vector<ChildProcess>& children, unsigned jobs,
                 const std::function<void(std::size_t, int)>& finished);

// "exited with code 3", "was killed by signal 11 (Segmentation fault)".
std::string describeWaitStatus(int status);

// The running program's own file (/proc/self/exe), to start copies of it.
std::filesystem::path selfExecutable();

}  // namespace mechsim::cli
