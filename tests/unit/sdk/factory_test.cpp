// The SDK's descriptor factories: a component or mechanism whose construction throws becomes nullptr
// (the contract's factories are noexcept), one that constructs is returned.
#include <gtest/gtest.h>

#include <memory>
#include <new>
#include <stdexcept>

#include "mechsim/sdk/component_base.hpp"
#include "mechsim/sdk/factory.hpp"

namespace mechsim::sdk {
namespace {

struct Fine final : ComponentBase {
  static constexpr const char* kKind = "test.fine";
  static constexpr const char* kDescription = "constructs";
  Fine() : ComponentBase(kKind, kDescription) {}
  void step(double, double) override {}
};

struct Throwing final : ComponentBase {
  Throwing() : ComponentBase("test.throwing", "throws") { throw std::runtime_error("no table"); }
  void step(double, double) override {}
};


TEST(SdkFactory, ThrowingConstructionBecomesNullptr) {
  const std::unique_ptr<Component> fine(createComponent<Fine>());
  ASSERT_NE(fine, nullptr);
  EXPECT_EQ(fine->info().kind, "test.fine");
  EXPECT_EQ(createComponent<Throwing>(), nullptr);
  // createMechanism<T> is the same guarded construction.
  EXPECT_EQ(createOrNull<Mechanism>([]() -> Mechanism* { throw std::bad_alloc(); }), nullptr);
  constexpr ComponentKind kind = componentKind<Fine>();
  EXPECT_STREQ(kind.name, "test.fine");
}

}  // namespace
}  // namespace mechsim::sdk
