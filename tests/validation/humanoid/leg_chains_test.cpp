// V19: the joint rows of the whole tree equal those of the thesis's per-leg chains (13 coordinates:
// the base and the 7 leg joints, with the leg's own pelvis copy). The per-leg chain is the tree with
// every body outside that leg massless (the other leg, trunk and arms then load nothing), solved by
// RNEA (an independent formulation) while the whole tree uses NOC; the joints outside the chain
// are given other values there, which must not matter. The thesis writes the chains with a ZYZ
// base; the joint rows do not depend on the base parametrisation (Dᵀ leaves them as they are, V21).
#include <gtest/gtest.h>

#include <algorithm>

#include "humanoid_test_util.hpp"
#include "mechsim/core/rnea.hpp"
#include "mechsim/humanoid/noc.hpp"
#include "mechsim/test/finite_difference.hpp"

namespace mechsim::test {
namespace {

using namespace humanoid;

TEST(HumanoidNoc, WholeTreeJointRowsEqualThePerLegChains) {
  const HumanoidModel whole;
  NocDynamics noc(whole);
  std::mt19937 rng(19);
  for (Side s : {Side::left, Side::right}) {
    const LegBodies& leg = whole.leg(s);
    const std::vector<int> chain = {0, leg.hipLink, leg.thigh, leg.shank, leg.ankleGhost, leg.ankle, leg.foot, leg.toes};
    HumanoidParameters p = HumanoidParameters::defaults();
    for (int k = 0; k < kBodyCount; ++k) {
      if (std::find(chain.begin(), chain.end(), k) != chain.end()) continue;
      const std::string body = "body." + bodyNames()[static_cast<std::size_t>(k)];
      p.set(body + ".inertia", {0, 0, 0, 0, 0, 0}, false);  // no mirroring onto the other side
      p.set(body + ".mass", {0.0}, false);
    }
    const HumanoidModel legChain(p);
    ASSERT_LT(legChain.tree().totalMass(), 0.6 * whole.tree().totalMass());  // the stripping took effect
    core::TreeData d(legChain.tree());
    const int v0 = leg.v0;  // ν index of the leg's hip pitch
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd q = randomHumanoidState(rng), v = Eigen::VectorXd::Random(kNv), a = Eigen::VectorXd::Random(kNv);
      noc.update(q, v);
      const Eigen::VectorXd b = noc.b(a, Eigen::VectorXd::Zero(6 * kBodyCount));
      // The chain sees only its 13 coordinates: every other joint gets other values.
      Eigen::VectorXd q2 = randomHumanoidState(rng), v2 = Eigen::VectorXd::Random(kNv), a2 = Eigen::VectorXd::Random(kNv);
      q2.head<7>() = q.head<7>();
      v2.head<6>() = v.head<6>();
      a2.head<6>() = a.head<6>();
      q2.segment<7>(v0 + 1) = q.segment<7>(v0 + 1);  // q has one entry more than ν (the quaternion)
      v2.segment<7>(v0) = v.segment<7>(v0);
      a2.segment<7>(v0) = a.segment<7>(v0);
      const Eigen::VectorXd tau = core::rnea(legChain.tree(), d, q2, v2, a2, nullptr);
      // Two formulations, O(100) N·m rows: round-off ~1e-13, asked 1e-10 relative.
      EXPECT_LT(relativeError(tau.segment<7>(v0), b.segment<7>(v0)), 1e-10) << sideName(s) << " trial " << trial;
    }
  }
}

}  // namespace
}  // namespace mechsim::test
