#include "slurm_submission.hpp"

#include <sys/wait.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "case_processes.hpp"
#include "mechsim/host/sweep_results.hpp"

namespace mechsim::cli {

namespace {

// A POSIX shell single-quoted word.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string readAll(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string slurmBatchScript(const std::string& sweepFile, const host::Sweep& sweep,
                             const std::vector<std::filesystem::path>& pluginPath, const SlurmOptions& options) {
  const std::filesystem::path folder = std::filesystem::absolute(host::caseRecordFolder(sweep.output));
  std::ostringstream s;
  s << "#!/bin/sh\n"
    << "# Written by `mechsim sweep --slurm`: task I of the array runs its share of the cases.\n"
    << "#SBATCH --job-name=mechsim-sweep\n"
    << "#SBATCH --array=0-" << options.arraySize - 1 << "\n"
    << "#SBATCH --output=" << (folder / "slurm-%A_%a.out").string() << "\n";
  if (options.partition) s << "#SBATCH --partition=" << *options.partition << "\n";
  if (options.time) s << "#SBATCH --time=" << *options.time << "\n";
  s << "cd " << quoted(std::filesystem::current_path().string()) << " || exit 1\n"
    << "exec " << quoted(selfExecutable().string()) << " sweep " << quoted(std::filesystem::absolute(sweepFile).string())
    << " --task \"$SLURM_ARRAY_TASK_ID\" --of " << options.arraySize << " --jobs \"${SLURM_CPUS_PER_TASK:-1}\"";
  for (const auto& p : pluginPath) s << " --plugin-path " << quoted(std::filesystem::absolute(p).string());
  s << "\n";
  return s.str();
}

void submitToSlurm(const std::string& sweepFile, const host::Sweep& sweep,
                   const std::vector<std::filesystem::path>& pluginPath, const SlurmOptions& options, bool quiet) {
  const std::filesystem::path folder = host::caseRecordFolder(sweep.output);
  std::filesystem::create_directories(folder);
  const std::filesystem::path script = folder / "sweep.sbatch";
  {
    std::ofstream out(script);
    out << slurmBatchScript(sweepFile, sweep, pluginPath, options);
    if (!out.flush()) throw std::runtime_error("cannot write " + script.string());
  }
  std::vector<std::string> argv = {"/bin/sh", "-c", "exec sbatch --parsable \"$@\"", "sbatch"};
  if (options.wait) argv.push_back("--wait");
  argv.push_back(script.string());
  const std::filesystem::path log = folder / "sbatch.log";
  int status = 0;
  runChildren({{argv, log}}, 1, [&](std::size_t, int s) { status = s; });
  const std::string answer = readAll(log);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("sbatch " + script.string() + " " + describeWaitStatus(status) + ": " + answer);
  if (!quiet)
    std::cerr << "mechsim sweep: submitted " << script.string() << " as Slurm job " << answer.substr(0, answer.find_first_of(";\n"))
              << " (" << options.arraySize << " array tasks)" << (options.wait ? ", finished" : "") << "\n";
}

}  // namespace mechsim::cli
