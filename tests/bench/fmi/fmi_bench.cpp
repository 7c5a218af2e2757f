// Export time of rus6.plant as an FMU (what `mechsim export-fmu rus6.plant` does after loading the
// plugins): probe instance and initialisation, bundle collection, modelDescription.xml, zip.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "mechsim/fmi/fmu_export.hpp"

namespace {

void exportRus6Plant(benchmark::State& state) {
  const mechsim::host::PluginRegistry plugins(mechsim::host::PluginRegistry::defaultSearchPath());
  mechsim::fmi::ExportOptions o;
  o.kind = "rus6.plant";
  o.fmiVersion = static_cast<int>(state.range(0));
  o.output = std::filesystem::temp_directory_path() / "mechsim_fmi_bench.fmu";
  o.binaryFolder = MECHSIM_FMU_BINARY_DIR;
  for (auto _ : state) mechsim::fmi::exportFmu(plugins, o);
  state.counters["fmu_bytes"] = static_cast<double>(std::filesystem::file_size(o.output));
  std::filesystem::remove(o.output);
}
BENCHMARK(exportRus6Plant)->Arg(3)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
