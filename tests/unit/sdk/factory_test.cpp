// The SDK's descriptor factories: a component or mechanism whose construction throws becomes nullptr
// (the contract's factories are noexcept), one that constructs is returned, through both the
// class factories and the make-function factories.
#include <gtest/gtest.h>

#include <memory>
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

std::unique_ptr<Component> makeFine() { return std::make_unique<Fine>(); }
std::unique_ptr<Component> makeThrowing() { return std::make_unique<Throwing>(); }
std::unique_ptr<Mechanism> makeNoMechanism() { throw std::bad_alloc(); }

TEST(SdkFactory, ThrowingConstructionBecomesNullptr) {
  const std::unique_ptr<Component> fine(createComponent<Fine>());
  ASSERT_NE(fine, nullptr);
  EXPECT_EQ(fine->info().kind, "test.fine");
  EXPECT_EQ(createComponent<Throwing>(), nullptr);
  const std::unique_ptr<Component> made(createComponentWith<makeFine>());
  ASSERT_NE(made, nullptr);
  EXPECT_EQ(made->info().kind, "test.fine");
  EXPECT_EQ(createComponentWith<makeThrowing>(), nullptr);
  EXPECT_EQ(createMechanismWith<makeNoMechanism>(), nullptr);
  constexpr ComponentKind kind = componentKind<Fine>();
  EXPECT_STREQ(kind.name, "test.fine");
}

}  // namespace
}  // namespace mechsim::sdk
