// rrrur3's visual description and body poses (Mechanism::visuals, bodyPoses) at the thesis trajectory
// samples: the platform where the IK was asked to put it and where FK finds it, each chain's base
// joint at o54 and each link 4 end on its platform joint o1413 (the loop closure), the joint points
// computed by hand from the parameters (rrrur3.md §3.4).
#include <gtest/gtest.h>

#include <memory>

#include "mechsim/core/rotations.hpp"
#include "mechsim/core/visual_shapes.hpp"
#include "mechsim/test/poses_at_samples.hpp"
#include "mechsim/rrrur3/parameters.hpp"
#include "mechsim/rrrur3_plugin/rrrur3_mechanism.hpp"

namespace {

using namespace mechsim;
using core::pointOf;
using core::rotationOf;

// Closed-form chain kinematics on ~0.15 m links and an IK solved to round-off: ~1e-15 m; the
// closure bound of the issue is 1e-9 m, and the same for the pose comparisons.
constexpr double kTolerance = 1e-9;
constexpr int kBodiesPerChain = 5;  // link1, link2, link3, cross, link4

TEST(Rrrur3Visuals, PosesFollowTheKinematicsAndTheLoopsClose) {
  std::unique_ptr<Mechanism> m = std::make_unique<rrrur3_plugin::Rrrur3Mechanism>();
  const rrrur3::Parameters p = rrrur3::Parameters::named("default");
  const VisualDescription& v = m->visuals();
  ASSERT_EQ(v.bodies.size(), 2u + 3 * kBodiesPerChain);
  EXPECT_EQ(v.bodies[1].name, "chain1.link1");
  EXPECT_EQ(v.bodies[5].parent, "chain1.cross");
  EXPECT_EQ(v.bodies.back().name, "platform");
  const auto posed = test::posesAtSamples(*m);
  ASSERT_FALSE(posed.empty());
  for (std::size_t s = 0; s < posed.size(); ++s) {
    const JointState& j = posed[s].joints;
    const std::vector<BodyPose>& poses = posed[s].poses;
    TaskState fk;
    ASSERT_TRUE(m->forwardKinematics(j, fk));
    const BodyPose& platform = poses.back();
    for (const Eigen::VectorXd& x : {posed[s].task.position, fk.position}) {
      EXPECT_LT((platform.position - x.head<3>()).norm(), kTolerance) << s;
      EXPECT_LT((rotationOf(platform) - core::zyzToMatrix(x.tail<3>())).norm(), kTolerance) << s;
    }
    for (int c = 0; c < rrrur3::kChains; ++c) {
      const rrrur3::ChainParameters& g = p.chain[static_cast<std::size_t>(c)];
      const Eigen::Vector3d o54 = core::Rz(g.beta10) * (Eigen::Vector3d(0, g.h21, 0) + core::Rx(g.beta32) * Eigen::Vector3d(0, g.h43, 0));
      const Eigen::Vector3d o1413 = (core::Rz(g.beta1615) * core::Ry(g.beta1716)).transpose() * Eigen::Vector3d(0, -g.h1514, 0);
      const BodyPose& link1 = poses[static_cast<std::size_t>(1 + kBodiesPerChain * c)];
      const BodyPose& link4 = poses[static_cast<std::size_t>(kBodiesPerChain * (c + 1))];
      EXPECT_LT((link1.position - o54).norm(), kTolerance) << "chain " << c + 1;
      EXPECT_LT((pointOf(link4, {0, g.h1312, 0}) - pointOf(platform, o1413)).norm(), kTolerance)
          << "chain " << c + 1 << ", sample " << s;
    }
  }
}

TEST(Rrrur3Visuals, RefusesJointsThatDoNotCloseAndFollowsTheParameters) {
  std::unique_ptr<Mechanism> m = std::make_unique<rrrur3_plugin::Rrrur3Mechanism>();
  JointState j;
  ASSERT_TRUE(m->inverseKinematics(m->samples()[1], {}, j));
  j.q[13] += 1e-3;  // chain 3's second joint turned off the loop
  std::vector<BodyPose> poses;
  const Outcome o = m->bodyPoses(j, poses);
  EXPECT_FALSE(o);
  EXPECT_NE(o.message.find("link 4 of chain 3 misses its platform joint"), std::string::npos) << o.message;
  ASSERT_TRUE(m->setParameter("chain2.h87", 0.16));
  EXPECT_DOUBLE_EQ(m->visuals().bodies[7].shapes[0].size.z(), 0.16);  // chain 2's link 2
  EXPECT_DOUBLE_EQ(m->visuals().bodies[2].shapes[0].size.z(), 0.15);  // chain 1's keeps 150 mm
}

}  // namespace
