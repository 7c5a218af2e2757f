// V37: the parameter sets `default` and `thesis` differ only in id.mode (spec §6.5). Checked on the
// echo (every key, 17 digits) and on the behaviour: the thesis set switched back to physical mode
// gives bit-identical inverse dynamics to the default set, so no hidden field differs either.
#include <gtest/gtest.h>

#include <sstream>

#include "humanoid_test_util.hpp"
#include "mechsim/humanoid/inverse_dynamics.hpp"

namespace mechsim::test {
namespace {

using namespace humanoid;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream is(text);
  for (std::string l; std::getline(is, l);) out.push_back(l);
  return out;
}

TEST(HumanoidParameterSets, DefaultAndThesisDifferOnlyInIdMode) {
  const HumanoidParameters def = HumanoidParameters::defaults(), th = HumanoidParameters::thesisSet();
  EXPECT_EQ(def.idMode, IdMode::physical);
  EXPECT_EQ(th.idMode, IdMode::thesis);
  const std::vector<std::string> a = lines(def.echo()), b = lines(th.echo());
  ASSERT_EQ(a.size(), b.size());
  std::vector<std::string> differing;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) differing.push_back(a[i] + " | " + b[i]);
  ASSERT_EQ(differing.size(), 1u) << (differing.empty() ? "" : differing.front());
  EXPECT_EQ(differing.front(), "id.mode: physical | id.mode: thesis");

  // Behaviour: exact equality (same arithmetic on the same numbers), on random 3D states in single
  // and double support.
  HumanoidParameters back = th;
  back.set("id.mode", 0.0);
  EXPECT_EQ(back.echo(), def.echo());
  const HumanoidModel mDef(def), mBack(back);
  HumanoidInverseDynamics idDef(mDef), idBack(mBack);
  std::mt19937 rng(37);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = randomHumanoidState(rng), v = Eigen::VectorXd::Random(kNv),
                          a = Eigen::VectorXd::Random(kNv);
    const bool stance[2] = {trial % 3 != 1, trial % 3 != 0};
    InverseDynamicsResult rDef, rBack;
    idDef.compute(q, v, a, stance, rDef);
    idBack.compute(q, v, a, stance, rBack);
    EXPECT_EQ(rDef.tau, rBack.tau) << trial;
    EXPECT_EQ(rDef.baseResidual, rBack.baseResidual) << trial;
    EXPECT_EQ(rDef.warning, rBack.warning) << trial;
  }
  EXPECT_EQ(mDef.tree().totalMass(), HumanoidModel(th).tree().totalMass());
}

}  // namespace
}  // namespace mechsim::test
