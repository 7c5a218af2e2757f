// The built blocks plugin, loaded with Boost.DLL as the host loads it: descriptor, kinds, and one
// instance of each kind created and destroyed while the library is held.
#include <gtest/gtest.h>

#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <memory>
#include <set>
#include <string>

#include "mechsim/blocks/pd_controller.hpp"
#include "mechsim/plugin.hpp"

namespace mechsim::test {
namespace {

TEST(BlocksPlugin, LoadsAndCreatesEveryKind) {
  const char* dir = std::getenv("MECHSIM_PLUGIN_DIR");
  ASSERT_NE(dir, nullptr) << "MECHSIM_PLUGIN_DIR is set by ctest";
  boost::dll::shared_library library(std::string(dir) + "/libmechsim_blocks.so");
  ASSERT_TRUE(library.has("mechsim_plugin"));
  const PluginDescriptor* descriptor = library.get_alias<PluginEntry>("mechsim_plugin")();
  ASSERT_NE(descriptor, nullptr);
  EXPECT_EQ(descriptor->abiMajor, kAbiMajor);
  EXPECT_EQ(descriptor->abiMinor, kAbiMinor);
  EXPECT_STREQ(descriptor->name, "blocks");
  EXPECT_EQ(descriptor->createMechanism, nullptr);

  std::set<std::string> expected = {"trajectory.quintic", "tracking.pose_error"};
  for (int width : blocks::kPdWidths) expected.insert(blocks::PdController::kindName(width));
  std::set<std::string> offered;
  for (std::uint32_t k = 0; k < descriptor->kindCount; ++k) {
    const ComponentKind& kind = descriptor->kinds[k];
    offered.insert(kind.name);
    std::unique_ptr<Component> instance(kind.create());
    ASSERT_NE(instance, nullptr) << kind.name;
    EXPECT_EQ(instance->info().kind, kind.name);
    EXPECT_EQ(instance->enterInitialization(0.0, 0.0, 1.0), Status::ok) << instance->lastMessage();
    EXPECT_EQ(instance->exitInitialization(), Status::ok) << instance->lastMessage();
    EXPECT_EQ(instance->doStep(0.0, 0.5), Status::ok) << instance->lastMessage();
  }
  EXPECT_EQ(offered, expected);
  // Only the entry point is exported (hidden visibility).
  EXPECT_FALSE(library.has("_ZN7mechsim6blocks12PdControllerC1Ei"));
}

}  // namespace
}  // namespace mechsim::test
