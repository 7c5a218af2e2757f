#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "arguments.hpp"
#include "case_processes.hpp"
#include "commands.hpp"
#include "mechsim/host/error.hpp"
#include "mechsim/host/sweep.hpp"
#include "mechsim/host/sweep_case.hpp"
#include "mechsim/host/sweep_results.hpp"
#include "plugin_options.hpp"
#include "slurm_submission.hpp"

namespace mechsim::cli {

namespace {

const char* kHelp =
    "usage: mechsim sweep SWEEP [--jobs N] [--summary-csv FILE] [--plugin-path DIR]... [--quiet]\n"
    "       mechsim sweep SWEEP --task I --of K [--jobs N] ...   run share I of K (a Slurm array task)\n"
    "       mechsim sweep SWEEP --collect [--summary-csv FILE]   merge the case results into the output\n"
    "       mechsim sweep SWEEP --slurm [--array-size K] [--partition P] [--time T] [--wait] ...\n"
    "\n"
    "Runs every case of the sweep file SWEEP (YAML, see host/README.md \"Parameter studies\"), each in a\n"
    "process of its own, and writes the results as HDF5 to the sweep's `output`.\n"
    "\n"
    "  --jobs N            cases running at a time (default: the number of cores)\n"
    "  --summary-csv FILE  also write the cases table as CSV\n"
    "  --task I --of K     run only the cases c with c mod K = I (0 <= I < K), without merging\n"
    "  --collect           merge the case results (e.g. of a Slurm array) into the output file\n"
    "  --slurm             write a Slurm batch script (<output>.cases/sweep.sbatch) and submit it with\n"
    "                      sbatch as a job array of K tasks (--array-size, default 4), each running\n"
    "                      `--task I --of K`; --partition and --time are passed to sbatch; with --wait,\n"
    "                      wait for the array to finish and collect\n"
    "  --plugin-path DIR   search DIR for plugins before MECHSIM_PLUGIN_PATH and the build's folder\n"
    "  --quiet             print errors only\n"
    "\n"
    "A case's result is kept in <output>.cases/<hash>.h5 as soon as it ends, so a sweep run again skips\n"
    "the cases that have results (the hash covers the base scenario's text, the stop, the metrics and\n"
    "the case's values). A case that fails or crashes is recorded as failed with its message; the\n"
    "sweep goes on. Exits 0 once every case has a result, 1 if the sweep or its base scenario is\n"
    "invalid.\n";

struct Options {
  std::string file;
  std::vector<std::filesystem::path> pluginPath;
  unsigned jobs = 1;
  bool quiet = false;
};

// Whole number in [0, limit).
std::size_t index(const Arguments& a, const std::string& option, const std::string& value, std::size_t limit) {
  char* end = nullptr;
  const long long n = std::strtoll(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0' || n < 0 || static_cast<unsigned long long>(n) >= limit)
    a.fail(option + " needs a whole number from 0 to " + std::to_string(limit - 1) + ", got '" + value + "'");
  return static_cast<std::size_t>(n);
}

// The child's side: run one case and leave its record.
int runOneCase(const Options& o, std::size_t id, const std::filesystem::path& record) {
  const host::Sweep sweep = host::loadSweep(o.file);
  const host::SweepBase base = host::loadSweepBase(sweep);
  const std::vector<host::SweepCase> cases = host::expandCases(sweep);
  if (id >= cases.size()) throw host::HostError("--run-case " + std::to_string(id) + ": the sweep has " + std::to_string(cases.size()) + " cases");
  // The sweep probed these files before it started any case; a plugin that crashes here ends only
  // this case, which the sweep records as failed.
  const host::PluginRegistry plugins = loadPlugins(o.pluginPath, false, host::PluginRegistry::Probe::unprobed);
  host::writeCaseRecord(record, host::runCase(sweep, base, cases[id], plugins));
  return 0;
}

std::string lastChars(const std::filesystem::path& file, std::size_t n) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text.size() > n ? "..." + text.substr(text.size() - n) : text;
}

// "12/64 cases, 1 failed, ETA 1:05".
class Progress {
 public:
  Progress(std::size_t total, bool show) : total_(total), show_(show), tty_(isatty(STDERR_FILENO) != 0) {}
  void finished(bool failed) {
    ++done_;
    failed_ += failed ? 1 : 0;
    if (!show_) return;
    const bool last = done_ == total_;
    if (!tty_ && !last && done_ * 10 / total_ == (done_ - 1) * 10 / total_) return;  // pipes: each 10 %
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    const auto eta = static_cast<long>(elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_) + 0.5);
    std::fprintf(stderr, "%smechsim sweep: %zu/%zu cases, %zu failed, ETA %ld:%02ld%s", tty_ ? "\r" : "", done_, total_,
                 failed_, eta / 60, eta % 60, tty_ && !last ? "" : "\n");
    std::fflush(stderr);
  }
  std::size_t failed() const noexcept { return failed_; }

 private:
  std::size_t total_, done_ = 0, failed_ = 0;
  bool show_, tty_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

// Runs the cases of `share` that have no record yet, `jobs` processes at a time.
void runCases(const Options& o, const host::Sweep& sweep, const host::SweepBase& base,
              const std::vector<host::SweepCase>& share) {
  const std::filesystem::path folder = host::caseRecordFolder(sweep.output);
  std::filesystem::create_directories(folder);
  std::vector<ChildProcess> children;
  std::vector<const host::SweepCase*> pending;
  const std::string self = selfExecutable().string();
  for (const auto& c : share) {
    const std::string hash = host::caseHash(sweep, base, c);
    const std::filesystem::path record = host::caseRecordFile(sweep.output, hash);
    if (const auto r = host::readCaseRecord(record); r && r->hash == hash) continue;  // resumed
    std::vector<std::string> argv = {self, "sweep", o.file, "--run-case", std::to_string(c.id), "--record", record.string()};
    for (const auto& p : o.pluginPath) argv.insert(argv.end(), {"--plugin-path", p.string()});
    children.push_back({argv, folder / (hash + ".log")});
    pending.push_back(&c);
  }
  if (!o.quiet)
    std::cerr << "mechsim sweep: " << share.size() << " cases, " << share.size() - pending.size()
              << " with results already, " << pending.size() << " to run on " << o.jobs << " job(s)\n";
  if (pending.empty()) return;
  Progress progress(pending.size(), !o.quiet);
  runChildren(children, o.jobs, [&](std::size_t k, int status) {
    const host::SweepCase& c = *pending[k];
    const std::string hash = host::caseHash(sweep, base, c);
    const std::filesystem::path record = host::caseRecordFile(sweep.output, hash);
    std::optional<host::CaseRecord> r = host::readCaseRecord(record);
    if (!r) {  // it crashed or was killed: its record says so, with the end of its output
      host::CaseRecord crashed;
      crashed.id = c.id;
      crashed.hash = hash;
      crashed.values = c.values;
      crashed.status = host::CaseStatus::failed;
      crashed.message = "the case's process " + describeWaitStatus(status) + " without a result; its output: " +
                        lastChars(children[k].log, 600);
      crashed.metrics.assign(sweep.metrics.size(), std::numeric_limits<double>::quiet_NaN());
      host::writeCaseRecord(record, crashed);
      r = crashed;
    }
    std::error_code ec;
    std::filesystem::remove(children[k].log, ec);
    progress.finished(r->status != host::CaseStatus::ok);
  });
}

int collect(const Options& o, const host::Sweep& sweep, const host::SweepBase& base,
            const std::vector<host::SweepCase>& cases, const std::optional<std::string>& summary) {
  const std::vector<host::CaseRecord> rows = host::writeSweepResults(sweep.output, sweep, base, cases);
  if (summary) host::writeSummaryCsv(*summary, sweep, rows);
  std::size_t ok = 0, failed = 0, missing = 0;
  for (const auto& r : rows) {
    ok += r.status == host::CaseStatus::ok;
    failed += r.status == host::CaseStatus::failed;
    missing += r.status == host::CaseStatus::missing;
  }
  if (!o.quiet)
    std::cerr << "mechsim sweep: " << rows.size() << " cases: " << ok << " ok, " << failed << " failed, " << missing
              << " without a result; results in " << sweep.output.string() << (summary ? " and " + *summary : "") << "\n";
  return missing == 0 ? 0 : 1;
}

}  // namespace

int sweepCommand(const std::vector<std::string>& argv) {
  Arguments args("sweep", argv);
  if (args.help()) {
    std::cout << kHelp;
    return 0;
  }
  Options o;
  const auto jobs = args.option("--jobs");
  const auto summary = args.option("--summary-csv");
  const auto runCase = args.option("--run-case");
  const auto record = args.option("--record");
  const auto task = args.option("--task");
  const auto of = args.option("--of");
  const bool collectOnly = args.flag("--collect");
  const bool slurm = args.flag("--slurm");
  SlurmOptions slurmOptions;
  const auto arraySize = args.option("--array-size");
  if (arraySize) slurmOptions.arraySize = positiveInteger(args, "--array-size", *arraySize);
  slurmOptions.partition = args.option("--partition");
  slurmOptions.time = args.option("--time");
  slurmOptions.wait = args.flag("--wait");
  if (!slurm && (arraySize || slurmOptions.partition || slurmOptions.time || slurmOptions.wait))
    args.fail("--array-size, --partition, --time and --wait are options of --slurm");
  o.quiet = args.flag("--quiet");
  o.jobs = jobs ? positiveInteger(args, "--jobs", *jobs) : std::max(1u, std::thread::hardware_concurrency());
  o.pluginPath = searchPath(args);
  o.file = args.positionals(1, 1, "SWEEP file")[0];
  if (task.has_value() != of.has_value()) args.fail("--task and --of go together");
  if ((runCase.has_value() + task.has_value() + collectOnly + slurm) > 1)
    args.fail("--run-case, --task, --collect and --slurm exclude each other");
  if (runCase.has_value() != record.has_value()) args.fail("--run-case and --record go together");
  if (runCase) return runOneCase(o, index(args, "--run-case", *runCase, SIZE_MAX), *record);

  const host::Sweep sweep = host::loadSweep(o.file);
  const host::SweepBase base = host::loadSweepBase(sweep);
  const std::vector<host::SweepCase> cases = host::expandCases(sweep);
  if (collectOnly) return collect(o, sweep, base, cases, summary);
  host::validateSweep(sweep, base, loadPlugins(o.pluginPath, !o.quiet));
  if (slurm) {
    submitToSlurm(o.file, sweep, o.pluginPath, slurmOptions, o.quiet);
    return slurmOptions.wait ? collect(o, sweep, base, cases, summary) : 0;
  }
  if (task) {
    const std::size_t k = positiveInteger(args, "--of", *of);
    const std::size_t i = index(args, "--task", *task, k);
    std::vector<host::SweepCase> share;
    for (const auto& c : cases)
      if (c.id % k == i) share.push_back(c);
    runCases(o, sweep, base, share);
    return 0;
  }
  runCases(o, sweep, base, cases);
  return collect(o, sweep, base, cases, summary);
}

}  // namespace mechsim::cli
