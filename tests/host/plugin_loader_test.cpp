// Plugin loading: the fixture plugin loads; every kind of bad plugin file is refused with a message
// naming the file and the reason, and a registry records it and keeps going.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>

#include <cstdlib>

#include <grp.h>
#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>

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

// A plugin file or search-path folder that others can write is a way into every run: warned about,
// once per path, naming it; the plugin still loads.
TEST(PluginRegistry, WarnsOncePerPathWritableByOthers) {
  const fs::path dir = scratchDir();
  const fs::path folder = dir / "plugins", file = folder / "libmechsim_host_fixture.so";
  fs::create_directory(folder);
  fs::copy_file(kFixturePlugin, file);
  fs::permissions(folder, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec);
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_TRUE(PluginRegistry({folder}).warnings().empty());

  fs::permissions(file, fs::perms::others_write, fs::perm_options::add);
  const PluginRegistry writableFile({folder, file, folder});  // the file is reached three times
  ASSERT_EQ(writableFile.warnings().size(), 1u);
  EXPECT_EQ(writableFile.warnings()[0], "plugin file '" + file.string() +
                                            "' is writable by every user, who could make mechsim run their code "
                                            "(chmod go-w it)");
  ASSERT_EQ(writableFile.plugins().size(), 1u);  // a warning, not a refusal

  fs::permissions(file, fs::perms::others_write, fs::perm_options::remove);
  fs::permissions(folder, fs::perms::others_write, fs::perm_options::add);
  const PluginRegistry writableFolder({folder, folder});
  ASSERT_EQ(writableFolder.warnings().size(), 1u);
  EXPECT_THAT(writableFolder.warnings()[0], HasSubstr("plugin folder '" + folder.string() + "' is writable by every user"));
  // A plugin file named on the path: its folder is checked too (whoever writes it can swap the file).
  const PluginRegistry single({file});
  ASSERT_EQ(single.warnings().size(), 1u);
  EXPECT_THAT(single.warnings()[0], HasSubstr("plugin folder '" + folder.string() + "'"));
}

TEST(PluginRegistry, GroupWriteWarnsUnlessTheGroupIsTheOwnersPrivateGroup) {
  const fs::path dir = scratchDir();
  const fs::path file = dir / "libmechsim_host_fixture.so";
  fs::copy_file(kFixturePlugin, file);
  fs::permissions(dir, fs::perms::owner_all);
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::group_write);
  struct stat s {};
  ASSERT_EQ(::stat(file.c_str(), &s), 0);
  const passwd* owner = getpwuid(s.st_uid);
  const group* g = getgrgid(s.st_gid);
  ASSERT_TRUE(owner && g);
  // A new file gets its creator's primary group; Debian names it after the user (root: group root).
  const bool privateGroup = owner->pw_gid == s.st_gid && std::string(g->gr_name) == owner->pw_name;
  const PluginRegistry registry({file});
  if (privateGroup) {
    EXPECT_TRUE(registry.warnings().empty()) << registry.warnings()[0];
  } else {
    ASSERT_EQ(registry.warnings().size(), 1u);
    EXPECT_THAT(registry.warnings()[0], HasSubstr("is writable by group '" + std::string(g->gr_name) + "'"));
  }
  // A group shared with others (only root, or a member, may give the file to it; else not tried).
  const group* shared = getgrnam("nogroup");
  if (shared && shared->gr_gid != s.st_gid && chown(file.c_str(), s.st_uid, shared->gr_gid) == 0) {
    const PluginRegistry registryShared({file});
    ASSERT_EQ(registryShared.warnings().size(), 1u);
    EXPECT_THAT(registryShared.warnings()[0], HasSubstr("'" + file.string() + "' is writable by group 'nogroup'"));
  }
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
