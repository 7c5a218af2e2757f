// Throughput of `mechsim sweep` on 8 cases of scenarios/rus6_tracking.yaml (kp over 8 values, the
// first 0.5 s: about 0.1-0.2 s of work per case): SweepJobs/1 and SweepJobs/2 run the sweep with
// --jobs 1 and 2 (cases_per_second: the speed-up on two cores), RunEach the same 8 cases with one
// `mechsim run` each, one after the other. SweepJobs/1 against RunEach is the per-case overhead of
// the sweep (its own process per case, the HDF5 record, the merge). Each iteration starts without
// results (no resume).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const fs::path kDir = fs::temp_directory_path() / "mechsim_sweep_bench";
constexpr int kCases = 8;

fs::path writeSweep() {
  fs::create_directories(kDir);
  const fs::path file = kDir / "kp.yaml";
  std::ofstream(file) << "scenario: " << MECHSIM_SOURCE_DIR << "/scenarios/rus6_tracking.yaml\n"
                      << "stop: 0.5\n"
                      << "vary: [{set: ctrl.kp, linspace: [100, 800, " << kCases << "]}]\n"
                      << "metrics: [{name: peak, max_abs: id.tau}]\n"
                      << "output: " << (kDir / "kp.h5").string() << "\n";
  return file;
}

void run(const std::string& command, benchmark::State& state) {
  if (std::system(command.c_str()) != 0) state.SkipWithError(("failed: " + command).c_str());
}

void SweepJobs(benchmark::State& state) {
  const fs::path sweep = writeSweep();
  const std::string command = std::string("'") + MECHSIM_BINARY + "' sweep '" + sweep.string() + "' --quiet --jobs " +
                              std::to_string(state.range(0));
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(kDir / "kp.h5.cases");
    state.ResumeTiming();
    run(command, state);
  }
  state.counters["cases_per_second"] = benchmark::Counter(static_cast<double>(kCases) * static_cast<double>(state.iterations()),
                                                          benchmark::Counter::kIsRate);
}
BENCHMARK(SweepJobs)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void RunEach(benchmark::State& state) {
  fs::create_directories(kDir);
  for (auto _ : state)
    for (int k = 0; k < kCases; ++k) {
      const double kp = 100.0 + 700.0 * k / (kCases - 1);
      run(std::string("'") + MECHSIM_BINARY + "' run '" + MECHSIM_SOURCE_DIR + "/scenarios/rus6_tracking.yaml' --quiet --stop 0.5 --threads 1 --set ctrl.kp=" +
              std::to_string(kp) + " -o '" + (kDir / "run.csv").string() + "'",
          state);
    }
  state.counters["cases_per_second"] = benchmark::Counter(static_cast<double>(kCases) * static_cast<double>(state.iterations()),
                                                          benchmark::Counter::kIsRate);
}
BENCHMARK(RunEach)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
