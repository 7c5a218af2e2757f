// Per-step cost of an imported FMU against the native kind of the same component, side by side:
//   PdStep/K       controller.pd1 alone (a trivial component), one step = setReal of its 5 inputs,
//                  doStep, getReal of its output; K = 0 native, 3 FMI 3.0 FMU, 2 FMI 2.0 FMU
//   Rus6Tracking/K the first 1 s of scenarios/rus6_tracking.yaml on one thread with rus6.plant
//                  native (K = 0) or as its FMU (K = 3, 2); the other components stay native
// The FMUs are exported by the library `mechsim export-fmu` uses, once, into a temporary folder.
// Report the CPU time per step (counter per_step) and the ratio FMU / native of the same run. Each
// Rus6Tracking iteration builds (untimed) a fresh diagram, so the FMU's binary and bundled libraries
// are fresh copies whose first steps fault their pages in: 1000 steps amortise that.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include "fmu_scenario.hpp"
#include "mechsim/fmi/fmu_export.hpp"
#include "mechsim/fmi/import/imported_fmu.hpp"
#include "mechsim/fmi/import/temporary_folder.hpp"
#include "mechsim/host/master.hpp"

namespace {

namespace fs = std::filesystem;
using mechsim::Component;
using mechsim::ValueRef;

const mechsim::host::PluginRegistry& plugins() {
  static const mechsim::host::PluginRegistry registry(mechsim::host::PluginRegistry::defaultSearchPath());
  return registry;
}

// The FMU of `kind` for FMI `version`, exported on first use.
fs::path fmuOf(const std::string& kind, int version) {
  static const mechsim::fmi::TemporaryFolder folder;
  static std::map<std::pair<std::string, int>, fs::path> made;
  auto& file = made[{kind, version}];
  if (file.empty()) {
    mechsim::fmi::ExportOptions o;
    o.kind = kind;
    o.fmiVersion = version;
    o.output = folder.path() / (kind + "_fmi" + std::to_string(version) + ".fmu");
    o.binaryFolder = MECHSIM_FMU_BINARY_DIR;
    mechsim::fmi::exportFmu(plugins(), o);
    file = o.output;
  }
  return file;
}

// Seconds (CPU) per step, printed with an SI prefix (e.g. 88.1ns).
void counters(benchmark::State& state, double stepsPerIteration) {
  state.counters["per_step"] =
      benchmark::Counter(stepsPerIteration, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void PdStep(benchmark::State& state) {
  const int version = static_cast<int>(state.range(0));
  std::shared_ptr<Component> c = version == 0 ? plugins().createComponent("controller.pd1")
                                              : mechsim::fmi::importFmu(fmuOf("controller.pd1", version), "pd").component;
  std::vector<ValueRef> inputs, outputs;
  for (const auto& v : c->info().variables) {
    if (v.causality == mechsim::Causality::input) inputs.push_back(v.valueRef);
    if (v.causality == mechsim::Causality::output) outputs.push_back(v.valueRef);
  }
  std::vector<double> in(inputs.size(), 0.25), out(outputs.size());
  c->enterInitialization(1e-8, 0.0, 1e9);
  c->exitInitialization();
  double t = 0.0;
  const double h = 1e-3;
  for (auto _ : state) {
    c->setReal(inputs.data(), inputs.size(), in.data());
    if (!mechsim::succeeded(c->doStep(t, h))) state.SkipWithError(c->lastMessage().c_str());
    c->getReal(outputs.data(), outputs.size(), out.data());
    benchmark::DoNotOptimize(out.data());
    t += h;
  }
  counters(state, 1.0);
}
BENCHMARK(PdStep)->Arg(0)->Arg(3)->Arg(2);

void Rus6Tracking(benchmark::State& state) {
  const int version = static_cast<int>(state.range(0));
  mechsim::host::Scenario s = mechsim::host::loadScenario(fs::path(MECHSIM_SCENARIO_DIR) / "rus6_tracking.yaml");
  mechsim::host::applyStop(s, "1");
  mechsim::host::Scenario run = s;
  if (version != 0) {
    const fs::path file = fmuOf("rus6.plant", version);
    const fs::path yaml = file.parent_path() / ("rus6_tracking_fmi" + std::to_string(version) + ".yaml");
    std::ofstream(yaml) << mechsim::fmi::test::withFmus(s, plugins(), [&](const mechsim::host::ComponentSpec& c) {
      return c.kind == "rus6.plant" ? file.string() : std::string();
    });
    run = mechsim::host::loadScenario(yaml);
  }
  mechsim::host::RunOptions options;
  options.threads = 1;
  options.adaptive = false;
  mechsim::host::DiscardSink sink;
  for (auto _ : state) {
    state.PauseTiming();  // instantiation (and unzipping) is not a step
    mechsim::host::Diagram d = mechsim::host::Diagram::build(run, plugins());
    state.ResumeTiming();
    mechsim::host::runDiagram(d, sink, options);
    state.PauseTiming();
    d = mechsim::host::Diagram();  // terminate and free outside the timing
    state.ResumeTiming();
  }
  counters(state, 1000.0);
}
BENCHMARK(Rus6Tracking)->Arg(0)->Arg(3)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
