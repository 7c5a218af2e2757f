// V37: the parameter sets `default` and `thesis` differ only in id.mode (humanoid.md §6.5). Checked on the
// echo (every key, 17 digits) and on the behaviour: the thesis set switched back to physical mode
// gives bit-identical inverse dynamics to the default set, so no hidden field differs either.
// V36 (the rules of humanoid.md §6.6 not already in model_and_ik_test.cpp): non-PSD and massless-with-inertia
// bodies rejected, a left key in a file mirrored when its right key is absent, geometry keys shared.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "mechsim/core/error.hpp"
#include "mechsim/core/tree_kinematics.hpp"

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

TEST(HumanoidParameterSets, OverrideRulesOfTheParameterFile) {
  HumanoidParameters p = HumanoidParameters::defaults();
  // Eigenvalues of this matrix are −1, 1, 3: not positive semidefinite (the triangle inequality holds).
  EXPECT_THROW(p.set("body.left.shank.inertia", {1.0, 1.0, 1.0, 2.0, 0.0, 0.0}), core::InvalidInputError);
  // Zero mass is allowed only with zero inertia.
  EXPECT_THROW(p.set("body.left.shank.mass", 0.0), core::InvalidInputError);
  EXPECT_EQ(p.echo(), HumanoidParameters::defaults().echo());  // a rejected key changes nothing

  // A file's left key is mirrored when its right key is absent; a geometry key moves both legs.
  const std::string path = ::testing::TempDir() + "humanoid_v36.yaml";
  std::ofstream(path) << "body.left.foot.com: [0.02, 0.01, -0.03]\ngeom.z65: 0.5\n";
  HumanoidParameters f = HumanoidParameters::defaults();
  f.loadFile(path);
  const HumanoidModel model(f);
  const auto lf = static_cast<std::size_t>(model.leg(Side::left).foot), rf = static_cast<std::size_t>(model.leg(Side::right).foot);
  EXPECT_EQ(f.bodies[lf].com, Eigen::Vector3d(0.02, 0.01, -0.03));
  EXPECT_EQ(f.bodies[rf].com, Eigen::Vector3d(0.02, -0.01, -0.03));
  core::TreeData d(model.tree());
  core::forwardKinematics(model.tree(), d, model.tree().neutralConfiguration());
  for (Side s : {Side::left, Side::right}) {
    const LegPoints lp = legPoints(model, d, s);
    // Sums of table lengths at the zero pose: round-off only (1e-15 m).
    EXPECT_LT((lp.knee - lp.hip - Eigen::Vector3d(0, 0, -0.5)).norm(), 1e-15) << sideName(s);
    EXPECT_LT((lp.ankle - lp.hip - Eigen::Vector3d(0, 0, -0.838)).norm(), 1e-15) << sideName(s);
  }
}

}  // namespace
}  // namespace mechsim::test
