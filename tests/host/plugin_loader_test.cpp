// Plugin loading: the fixture plugin loads; every kind of bad plugin file is refused with a message
// naming the file and the reason, and a registry records it and keeps going.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>

#include <cstdlib>

#include "host_test_support.hpp"
#include "mechsim/host/plugin_loader.hpp"

namespace mechsim::host::test {
namespace {

using ::testing::HasSubstr;

std::string loadError(const fs::path& file) {
  try {
    Plugin::load(file);
  } catch (const PluginLoadError& e) {
    return e.what();
  }
  ADD_FAILURE() << file << " was loaded";
  return "";
}

TEST(PluginLoader, LoadsFixturePluginAndReadsItsDescriptor) {
  const auto plugin = Plugin::load(kFixturePlugin);
  EXPECT_EQ(plugin->name(), "host_fixture");
  EXPECT_EQ(plugin->version(), "0.1.0");
  EXPECT_EQ(plugin->abiMajor(), kAbiMajor);
  EXPECT_EQ(plugin->abiMinor(), kAbiMinor);
  ASSERT_NE(plugin->findKind("fixture.gain"), nullptr);
  EXPECT_EQ(plugin->findKind("fixture.nope"), nullptr);
  EXPECT_EQ(plugin->createComponent("fixture.gain")->info().kind, "fixture.gain");
}

TEST(PluginLoader, MissingFileIsRefused) {
  const std::string e = loadError(kFixtureDir / "libmechsim_absent.so");
  EXPECT_THAT(e, HasSubstr("libmechsim_absent.so"));
  EXPECT_THAT(e, HasSubstr("no such file"));
}

TEST(PluginLoader, SharedLibraryWithoutEntryPointIsRefused) {
  const std::string e = loadError(kBrokenDir / "libmechsim_host_not_a_plugin.so");
  EXPECT_THAT(e, HasSubstr("libmechsim_host_not_a_plugin.so"));
  EXPECT_THAT(e, HasSubstr("not a mechsim plugin (no 'mechsim_plugin' entry point)"));
}

TEST(PluginLoader, FileThatIsNoSharedLibraryIsRefused) {
  const std::string e = loadError(kBrokenDir / "libgarbage.so");
  EXPECT_THAT(e, HasSubstr("libgarbage.so"));
  EXPECT_THAT(e, HasSubstr("cannot be loaded as a shared library"));
}

TEST(PluginLoader, DifferentAbiMajorIsRefusedNamingBothVersions) {
  const std::string e = loadError(kBrokenDir / "libmechsim_host_fixture_future_abi.so");
  EXPECT_THAT(e, HasSubstr("libmechsim_host_fixture_future_abi.so"));
  // The fixture declares ABI (kAbiMajor + 1).3.
  EXPECT_THAT(e, HasSubstr("plugin ABI version " + std::to_string(kAbiMajor + 1) + ".3"));
  EXPECT_THAT(e, HasSubstr("host's ABI version " + std::to_string(kAbiMajor) + "." + std::to_string(kAbiMinor)));
}

TEST(PluginRegistry, FilesThatCrashOrHangWhileLoadingFailOnlyTheProbe) {
  // Each file is loaded in a child process first: the host survives and names the file and how it failed.
  const fs::path dir = scratchDir();
  const fs::path truncated = dir / "libtruncated.so";
  fs::copy_file(kFixturePlugin, truncated);
  fs::resize_file(truncated, fs::file_size(kFixturePlugin) / 2);
  const PluginRegistry registry({kFixtureDir, kCrashingDir, truncated});
  ASSERT_EQ(registry.plugins().size(), 1u);
  EXPECT_EQ(registry.plugins()[0]->name(), "host_fixture");
  std::map<std::string, std::string> reasons;  // file name -> reason
  for (const auto& f : registry.failures()) reasons[f.file.filename().string()] = f.reason;
  ASSERT_EQ(reasons.size(), 4u);
  // SIGSEGV, or SIGABRT under AddressSanitizer, whose handler reports the SIGSEGV and aborts.
  EXPECT_THAT(reasons["libmechsim_host_crash_on_load.so"],
              HasSubstr("crash_on_load.so': loading it crashed the probing process (signal"));
  EXPECT_THAT(reasons["libmechsim_host_throwing_entry.so"], HasSubstr("the entry point threw: descriptor not ready"));
  EXPECT_THAT(reasons["libmechsim_host_plain_function.so"], HasSubstr("loading it crashed the probing process (signal"));
  // dlopen itself dies of the truncation (SIGBUS where the mapped file ends): the host would have.
  EXPECT_THAT(reasons["libtruncated.so"], HasSubstr("loading it crashed the probing process (signal"));
  EXPECT_EQ(registry.pluginForKind("fixture.gain")->name(), "host_fixture");  // the good plugin is usable
}

TEST(PluginRegistry, AHangingFileIsKilledAfterTheProbeTimeOut) {
  const PluginRegistry registry({kHangingDir});
  ASSERT_EQ(registry.failures().size(), 1u);
  EXPECT_THAT(registry.failures()[0].reason,
              HasSubstr("libmechsim_host_hanging.so': did not finish loading within 10000 ms"));
}

TEST(PluginRegistry, RecordsEveryFailureAndKeepsTheGoodPlugins) {
  const PluginRegistry registry({kFixtureDir, kBrokenDir, kFixtureDir / "no-such-folder"});
  ASSERT_EQ(registry.plugins().size(), 1u);
  EXPECT_EQ(registry.plugins()[0]->name(), "host_fixture");

  // broken-plugins holds four bad files; the missing folder is the fifth failure.
  ASSERT_EQ(registry.failures().size(), 5u);
  std::string all;
  for (const auto& f : registry.failures()) all += f.reason + "\n";
  EXPECT_THAT(all, HasSubstr("plugin ABI version"));
  EXPECT_THAT(all, HasSubstr("not a mechsim plugin"));
  EXPECT_THAT(all, HasSubstr("cannot be loaded as a shared library"));
  EXPECT_THAT(all, HasSubstr("duplicate component kind 'fixture.gain' (plugin 'host_fixture_duplicate'), already "
                             "provided by plugin 'host_fixture'"));
  EXPECT_THAT(all, HasSubstr("plugin folder '" + (kFixtureDir / "no-such-folder").string() + "' does not exist"));

  // The host goes on: the good plugin's kinds are usable, the first provider of a kind wins.
  EXPECT_EQ(registry.pluginForKind("fixture.gain")->name(), "host_fixture");
  EXPECT_EQ(registry.createComponent("fixture.integrator")->info().kind, "fixture.integrator");
}

TEST(PluginRegistry, SameFileTwiceOnThePathIsLoadedOnce) {
  const PluginRegistry registry({kFixtureDir, kFixturePlugin});
  EXPECT_EQ(registry.plugins().size(), 1u);
  EXPECT_TRUE(registry.failures().empty());
}

TEST(PluginRegistry, UnknownKindNamesTheKnownKinds) {
  try {
    fixturePlugins().createComponent("fixture.nope");
    FAIL() << "created an unknown kind";
  } catch (const PluginLoadError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown component kind 'fixture.nope'"));
    EXPECT_THAT(e.what(), HasSubstr("fixture.gain"));
  }
}

TEST(PluginRegistry, InstancesKeepTheirLibraryLoaded) {
  std::shared_ptr<Component> gain;
  std::shared_ptr<Mechanism> mechanism;
  {
    const PluginRegistry registry({kFixtureDir});
    gain = registry.createComponent("fixture.gain");
    mechanism = registry.createMechanism("host_fixture");
  }
  // The registry and its plugins are gone; calling into the instances runs code of the library,
  // which would crash (or fail under ASan) had it been unloaded.
  EXPECT_EQ(gain->info().kind, "fixture.gain");
  EXPECT_EQ(gain->enterInitialization(1e-8, 0.0, 1.0), Status::ok);
  EXPECT_EQ(mechanism->description().parameterSets, (std::vector<std::string>{"default", "thesis"}));
}

TEST(PluginRegistry, CreateMechanismOfUnknownPluginIsRefused) {
  EXPECT_THROW(fixturePlugins().createMechanism("nope"), PluginLoadError);
}

TEST(PluginRegistry, DefaultSearchPathPutsCommandLineThenEnvironmentThenBuildFolder) {
  ::setenv("MECHSIM_PLUGIN_PATH", "/env/a::/env/b", 1);
  const auto path = PluginRegistry::defaultSearchPath({"/cli"});
  ::unsetenv("MECHSIM_PLUGIN_PATH");
  ASSERT_EQ(path.size(), 4u);  // the empty entry between the colons is skipped
  EXPECT_EQ(path[0], "/cli");
  EXPECT_EQ(path[1], "/env/a");
  EXPECT_EQ(path[2], "/env/b");
  EXPECT_EQ(path[3], fs::path(MECHSIM_BUILD_PLUGIN_DIR));
}

}  // namespace
}  // namespace mechsim::host::test
