// rus6's visual description and body poses (Mechanism::visuals, bodyPoses) at the thesis trajectory
// samples: the platform where the IK was asked to put it and where FK finds it, every crank pivot at
// its base point, every crank end at its rod's U joint, and every rod end on its platform joint
// (the loop closure), with the joint points computed by hand from the parameters.
#include <gtest/gtest.h>

#include <cmath>

#include "mechsim/core/rotations.hpp"
#include "mechsim/core/visual_shapes.hpp"
#include "mechsim/test/poses_at_samples.hpp"
#include "mechsim/rus6/parameters.hpp"
#include "mechsim/rus6_plugin/rus6_mechanism.hpp"

namespace {

using namespace mechsim;
using core::pointOf;
using core::rotationOf;

// IK and the forward chain are closed form on ~0.3 m links: round-off ~1e-15 m; the closure bound
// of the issue is 1e-9 m, and the same for the pose comparisons.
constexpr double kTolerance = 1e-9;

TEST(Rus6Visuals, PosesFollowTheKinematicsAndTheLoopsClose) {
  auto m = std::make_unique<rus6_plugin::Rus6Mechanism>();
  const rus6::Parameters p = rus6::parameterSet("default");
  const VisualDescription& v = m->visuals();
  ASSERT_EQ(v.bodies.size(), 14u);
  EXPECT_EQ(v.bodies[0].name, "base");
  EXPECT_EQ(v.bodies[3].name, "leg2.crank");
  EXPECT_EQ(v.bodies[3].parent, "base");
  EXPECT_EQ(v.bodies[13].name, "platform");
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
    for (int i = 0; i < rus6::kLegs; ++i) {
      const rus6::LegGeometry& g = p.legs[static_cast<std::size_t>(i)];
      const BodyPose &crank = poses[static_cast<std::size_t>(1 + 2 * i)], &rod = poses[static_cast<std::size_t>(2 + 2 * i)];
      const Eigen::Vector3d A = g.d3 * Eigen::Vector3d(std::cos(g.delta2), std::sin(g.delta2), 0);
      const Eigen::Vector3d S = g.d14 * Eigen::Vector3d(std::cos(g.delta13), std::sin(g.delta13), 0);
      EXPECT_LT((crank.position - A).norm(), kTolerance) << "leg " << i + 1;
      EXPECT_LT((pointOf(crank, {0, g.d6, 0}) - rod.position).norm(), kTolerance) << "leg " << i + 1;
      EXPECT_LT((pointOf(rod, {0, g.d9, 0}) - pointOf(platform, S)).norm(), kTolerance) << "leg " << i + 1 << ", sample " << s;
    }
  }
}

TEST(Rus6Visuals, RefusesJointsThatDoNotCloseAndFollowsTheParameters) {
  auto m = std::make_unique<rus6_plugin::Rus6Mechanism>();
  JointState j;
  ASSERT_TRUE(m->inverseKinematics(m->samples()[1], {}, j));
  j.q[6] += 1e-3;  // leg 2's crank turned off the loop: its rod end moves ~1e-4 m
  std::vector<BodyPose> poses;
  const Outcome o = m->bodyPoses(j, poses);
  EXPECT_FALSE(o);
  EXPECT_NE(o.message.find("leg 2 misses its platform joint"), std::string::npos) << o.message;
  ASSERT_TRUE(m->setParameter("leg1.d9", 0.35));
  const Shape& rod = m->visuals().bodies[2].shapes[0];
  EXPECT_EQ(rod.kind, ShapeKind::capsule);
  EXPECT_DOUBLE_EQ(rod.size.z(), 0.35);
  EXPECT_DOUBLE_EQ(m->visuals().bodies[4].shapes[0].size.z(), 0.3);  // leg 2 keeps d9
}

}  // namespace
