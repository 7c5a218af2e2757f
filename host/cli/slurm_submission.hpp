#pragma once
// `mechsim sweep --slurm`: a batch script that runs the sweep as a Slurm job array (task I of K runs
// `mechsim sweep FILE --task I --of K`), submitted with sbatch. Scheduling, retries and accounting
// are Slurm's; mechsim only writes the script and reads sbatch's answer.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mechsim/host/sweep.hpp"

namespace mechsim::cli {

struct SlurmOptions {
  unsigned arraySize = 4;
  std::optional<std::string> partition, time;
  bool wait = false;  // sbatch --wait: return when every task has ended
};

// The batch script's text: `#SBATCH` lines for the array, its log files and the options, then the
// task's command (this program, absolute paths, the submitting folder as working directory).
std::string slurmBatchScript(const std::string& sweepFile, const host::Sweep& sweep,
                             const std::vector<std::filesystem::path>& pluginPath, const SlurmOptions& options);

// Writes the script to <output>.cases/sweep.sbatch and runs sbatch on it; throws std::runtime_error
// naming sbatch's output if it fails.
void submitToSlurm(const std::string& sweepFile, const host::Sweep& sweep,
                   const std::vector<std::filesystem::path>& pluginPath, const SlurmOptions& options, bool quiet);

}  // namespace mechsim::cli
