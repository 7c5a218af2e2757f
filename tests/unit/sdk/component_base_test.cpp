// ComponentBase: lifecycle enforcement, refusal of bad values, warnings from hooks and from reads of
// undefined outputs, explicit-set tracking and save/restore, on a small integrator component x' = u.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "mechsim/sdk/component_base.hpp"

namespace {

using mechsim::Status;

class Integrator : public mechsim::sdk::ComponentBase {
 public:
  Integrator() : ComponentBase("test.integrator", "x' = u") {
    gainRef = addParameter("gain", &gain, "1", "input gain");
    limitRef = addParameter("warn_above", &warnAbove, "1", "warn when |x| exceeds this");
    inputRef = addInput("u", &u, "1", "rate");
    outputRef = addOutput("x", &x, "1", "state", mechsim::sdk::stateOnly);
    doubledRef = addOutput("twice_u", &twiceU, "1", "2 u (feedthrough)", mechsim::sdk::dependsOn({inputRef}));
    inverseRef = addOutput("inverse_u", &inverseU, "1", "1 / u; NaN at u = 0", mechsim::sdk::dependsOn({inputRef}));
    explainUndefined(inverseRef, [] { return std::string("inverse_u is undefined at u = 0"); });
  }
  using ComponentBase::explainUndefined;
  using ComponentBase::isExplicitlySet;
  mechsim::ValueRef gainRef, limitRef, inputRef, outputRef, doubledRef, inverseRef;

 private:
  void onEnterInitialization(double, double, double) override {
    if (gain < 0) throw std::invalid_argument("parameter 'gain' must be >= 0");
  }
  void evaluateOutputs() override {
    twiceU = 2.0 * u;
    inverseU = u == 0.0 ? std::numeric_limits<double>::quiet_NaN() : 1.0 / u;
  }
  void step(double, double h) override {
    x += gain * u * h;
    if (std::abs(x) > warnAbove) warn("x = " + std::to_string(x) + " exceeds warn_above");
  }
  double gain = 1.0, warnAbove = 1e9, u = 0.0, x = 0.0, twiceU = 0.0, inverseU = 0.0;
};

// String state: `log` appends the String input `word` at every step.
class Log : public mechsim::sdk::ComponentBase {
 public:
  Log() : ComponentBase("test.log", "log += word at every step") {
    wordRef = addInput("word", &word, "appended at every step");
    logRef = addOutput("log", &log, "the words of every step, in order", mechsim::sdk::stateOnly);
  }
  mechsim::ValueRef wordRef, logRef;

 private:
  void step(double, double) override { log += word; }
  std::string word, log;
};

std::string text(mechsim::Component& c, mechsim::ValueRef ref) {
  const char* value = nullptr;
  EXPECT_EQ(c.getString(&ref, 1, &value), Status::ok) << c.lastMessage();
  return value != nullptr ? value : "(null)";
}

void setText(mechsim::Component& c, mechsim::ValueRef ref, const char* value) {
  EXPECT_EQ(c.setString(&ref, 1, &value), Status::ok) << c.lastMessage();
}

double get(Integrator& c, mechsim::ValueRef ref) {
  double value = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(mechsim::succeeded(c.getReal(&ref, 1, &value))) << c.lastMessage();
  return value;
}

void set(Integrator& c, mechsim::ValueRef ref, double value) {
  EXPECT_EQ(c.setReal(&ref, 1, &value), Status::ok) << c.lastMessage();
}

TEST(ComponentBase, OutOfOrderCallsReturnErrorAndNameThePhase) {
  Integrator c;
  EXPECT_EQ(c.doStep(0.0, 0.1), Status::error);
  EXPECT_NE(c.lastMessage().find("doStep called in phase 'instantiated'"), std::string::npos) << c.lastMessage();
  EXPECT_EQ(c.exitInitialization(), Status::error);
  ASSERT_EQ(c.enterInitialization(0.0, 0.0, 1.0), Status::ok);
  EXPECT_EQ(c.enterInitialization(0.0, 0.0, 1.0), Status::error);
  ASSERT_EQ(c.exitInitialization(), Status::ok);
  ASSERT_EQ(c.terminate(), Status::ok);
  EXPECT_EQ(c.doStep(0.0, 0.1), Status::error);
  double v = 1.0;
  EXPECT_EQ(c.setReal(&c.inputRef, 1, &v), Status::error);
}

TEST(ComponentBase, RefusesNonFiniteValuesAndChangesNothing) {
  Integrator c;
  const mechsim::ValueRef refs[] = {c.gainRef, c.inputRef};
  const double values[] = {2.0, std::numeric_limits<double>::infinity()};
  EXPECT_EQ(c.setReal(refs, 2, values), Status::error);
  EXPECT_NE(c.lastMessage().find("'u'"), std::string::npos) << c.lastMessage();
  EXPECT_EQ(get(c, c.gainRef), 1.0);  // the finite element of the refused call was not written
  EXPECT_FALSE(c.isExplicitlySet(c.gainRef));
}

TEST(ComponentBase, RefusesWritingOutputsAndFixedParametersWhileStepping) {
  Integrator c;
  ASSERT_EQ(c.enterInitialization(0.0, 0.0, 1.0), Status::ok);
  ASSERT_EQ(c.exitInitialization(), Status::ok);
  double v = 1.0;
  EXPECT_EQ(c.setReal(&c.outputRef, 1, &v), Status::error);
  EXPECT_EQ(c.setReal(&c.gainRef, 1, &v), Status::error);
  EXPECT_NE(c.lastMessage().find("fixed after initialization"), std::string::npos) << c.lastMessage();
}

TEST(ComponentBase, HookExceptionsBecomeErrorStatusWithTheMessage) {
  Integrator c;
  set(c, c.gainRef, -1.0);
  EXPECT_EQ(c.enterInitialization(0.0, 0.0, 1.0), Status::error);
  EXPECT_NE(c.lastMessage().find("parameter 'gain' must be >= 0"), std::string::npos) << c.lastMessage();
}

TEST(ComponentBase, FeedthroughOutputsFollowInputsAtTheSameInstant) {
  Integrator c;
  ASSERT_EQ(c.enterInitialization(0.0, 0.0, 1.0), Status::ok);
  ASSERT_EQ(c.exitInitialization(), Status::ok);
  set(c, c.inputRef, 3.0);
  EXPECT_EQ(get(c, c.doubledRef), 6.0);
  EXPECT_EQ(c.info().variables[c.doubledRef].dependsOn, std::vector<mechsim::ValueRef>{c.inputRef});
  EXPECT_TRUE(c.info().variables[c.outputRef].dependsOn.empty());  // declared sdk::stateOnly
}

// An output's feedthrough has no default: neither `Feedthrough{}` nor a plain vector of references
// is one, so an addOutput without sdk::dependsOn or sdk::stateOnly does not compile.
static_assert(!std::is_default_constructible_v<mechsim::sdk::Feedthrough>);
static_assert(!std::is_convertible_v<std::vector<mechsim::ValueRef>, mechsim::sdk::Feedthrough>);

TEST(ComponentBase, WarnFromAStepReturnsWarningAndKeepsTheStep) {
  Integrator c;
  set(c, c.limitRef, 0.15);
  ASSERT_EQ(c.enterInitialization(0.0, 0.0, 1.0), Status::ok);
  ASSERT_EQ(c.exitInitialization(), Status::ok);
  set(c, c.inputRef, 1.0);
  EXPECT_EQ(c.doStep(0.0, 0.1), Status::ok);
  EXPECT_EQ(c.doStep(0.1, 0.1), Status::warning);
  EXPECT_NE(c.lastMessage().find("exceeds warn_above"), std::string::npos) << c.lastMessage();
  EXPECT_DOUBLE_EQ(get(c, c.outputRef), 0.2);
  EXPECT_EQ(c.doStep(0.2, 0.1), Status::warning);  // still above: warned again
}

TEST(ComponentBase, ReadingAnUndefinedOutputWarnsOncePerStretch) {
  Integrator c;
  ASSERT_EQ(c.enterInitialization(0.0, 0.0, 1.0), Status::ok);
  ASSERT_EQ(c.exitInitialization(), Status::ok);  // u = 0: inverse_u is NaN, but nobody read it
  double x = 0.0;
  EXPECT_EQ(c.getReal(&c.doubledRef, 1, &x), Status::ok) << "other outputs read without a word";
  EXPECT_EQ(c.getReal(&c.inverseRef, 1, &x), Status::warning);
  EXPECT_NE(c.lastMessage().find("inverse_u is undefined at u = 0"), std::string::npos) << c.lastMessage();
  EXPECT_TRUE(std::isnan(x));
  EXPECT_EQ(c.getReal(&c.inverseRef, 1, &x), Status::ok) << "the same stretch of NaN values is reported once";
  set(c, c.inputRef, 2.0);
  EXPECT_EQ(c.getReal(&c.inverseRef, 1, &x), Status::ok);
  EXPECT_EQ(x, 0.5);
  set(c, c.inputRef, 0.0);
  EXPECT_EQ(c.getReal(&c.inverseRef, 1, &x), Status::warning) << "a new stretch is reported anew";
  EXPECT_THROW(c.explainUndefined(c.inputRef, [] { return std::string(); }), std::invalid_argument);
}

TEST(ComponentBase, TracksExplicitlySetVariables) {
  Integrator c;
  EXPECT_FALSE(c.isExplicitlySet(c.gainRef));
  set(c, c.gainRef, 1.0);  // the same as the start value, but given by the user
  EXPECT_TRUE(c.isExplicitlySet(c.gainRef));
  EXPECT_FALSE(c.isExplicitlySet(c.limitRef));
}

TEST(ComponentBase, RestoreStateRepeatsStepsBitForBit) {
  Integrator c;
  ASSERT_EQ(c.enterInitialization(0.0, 0.0, 1.0), Status::ok);
  ASSERT_EQ(c.exitInitialization(), Status::ok);
  set(c, c.inputRef, 0.3);
  ASSERT_EQ(c.doStep(0.0, 0.1), Status::ok);
  mechsim::ComponentState saved;
  ASSERT_EQ(c.saveState(saved), Status::ok);
  ASSERT_EQ(c.doStep(0.1, 0.1), Status::ok);
  const double first = get(c, c.outputRef);
  ASSERT_EQ(c.restoreState(saved), Status::ok);
  ASSERT_EQ(c.doStep(0.1, 0.1), Status::ok);
  EXPECT_EQ(get(c, c.outputRef), first);
}

TEST(ComponentBase, RestoreStateBringsBackStringValues) {
  Log c;
  ASSERT_EQ(c.enterInitialization(0.0, 0.0, 1.0), Status::ok);
  ASSERT_EQ(c.exitInitialization(), Status::ok);
  setText(c, c.wordRef, "a ");
  ASSERT_EQ(c.doStep(0.0, 0.1), Status::ok);
  mechsim::ComponentState saved;
  ASSERT_EQ(c.saveState(saved), Status::ok);
  EXPECT_EQ(saved.texts.size(), 2u);  // word and log
  setText(c, c.wordRef, "longer word, with commas;");
  ASSERT_EQ(c.doStep(0.1, 0.1), Status::ok);
  ASSERT_EQ(text(c, c.logRef), "a longer word, with commas;");
  ASSERT_EQ(c.restoreState(saved), Status::ok);
  EXPECT_EQ(text(c, c.logRef), "a ");
  EXPECT_EQ(text(c, c.wordRef), "a ");
  ASSERT_EQ(c.doStep(0.1, 0.1), Status::ok);
  EXPECT_EQ(text(c, c.logRef), "a a ");
  // A state with another number of texts is not one of this component.
  saved.texts.pop_back();
  EXPECT_EQ(c.restoreState(saved), Status::error);
  EXPECT_NE(c.lastMessage().find("restoreState: the state is not one of this component"), std::string::npos)
      << c.lastMessage();
  EXPECT_EQ(text(c, c.logRef), "a a ");  // nothing changed
}

}  // namespace
