// The humanoid's visual description and body poses (Mechanism::visuals, bodyPoses) at its samples:
// the pelvis where the IK was asked to put it and where FK finds it, the ankle centres at the task's
// foot points and the toes frames at the task's foot angles, the hips at the pelvis offsets computed
// by hand (humanoid.md §4.1), and the soles drawn as the parameters' sole rectangle.
#include <gtest/gtest.h>

#include "mechsim/core/rotations.hpp"
#include "mechsim/core/visual_shapes.hpp"
#include "mechsim/humanoid/parameters.hpp"
#include "mechsim/humanoid_plugin/humanoid_mechanism.hpp"
#include "mechsim/test/poses_at_samples.hpp"

namespace mechsim::humanoid_plugin {
namespace {

using core::pointOf;
using core::rotationOf;

// Closed-form leg IK and the tree's forward kinematics on ~1 m lengths: round-off ~1e-15 m; 1e-9
// as the issue asks of the parallel mechanisms' closure.
constexpr double kTolerance = 1e-9;

int bodyIndex(const VisualDescription& v, const std::string& name) {
  for (std::size_t i = 0; i < v.bodies.size(); ++i)
    if (v.bodies[i].name == name) return static_cast<int>(i);
  ADD_FAILURE() << "no body " << name;
  return 0;
}

TEST(HumanoidVisuals, PosesFollowTheKinematics) {
  HumanoidMechanism m;
  const humanoid::HumanoidParameters p = humanoid::HumanoidParameters::defaults();
  const VisualDescription& v = m.visuals();
  ASSERT_EQ(v.bodies.size(), 23u);
  EXPECT_EQ(v.bodies[0].parent, "world");
  EXPECT_EQ(v.bodies[static_cast<std::size_t>(bodyIndex(v, "left.shank"))].parent, "left.thigh");
  const auto posed = mechsim::test::posesAtSamples(m);
  ASSERT_FALSE(posed.empty());
  for (std::size_t s = 0; s < posed.size(); ++s) {
    const JointState& j = posed[s].joints;
    const std::vector<BodyPose>& poses = posed[s].poses;
    TaskState fk;
    const Outcome o = m.forwardKinematics(j, fk);
    ASSERT_TRUE(o || o.status == Status::warning) << o.message;
    for (const Eigen::VectorXd& x : {posed[s].task.position, fk.position}) {
      EXPECT_LT((poses[0].position - x.head<3>()).norm(), kTolerance) << s;
      EXPECT_LT((rotationOf(poses[0]) - core::zyzToMatrix(x.segment<3>(3))).norm(), kTolerance) << s;
      int i = 1;
      for (const char* side : {"left", "right"}) {  // ik.foot_point defaults to the ankle centre
        const BodyPose& ankle = poses[static_cast<std::size_t>(bodyIndex(v, std::string(side) + ".ankle_ghost"))];
        const BodyPose& toes = poses[static_cast<std::size_t>(bodyIndex(v, std::string(side) + ".toes"))];
        EXPECT_LT((ankle.position - x.segment<3>(6 * i)).norm(), kTolerance) << side << ", sample " << s;
        EXPECT_LT((rotationOf(toes) - core::zyzToMatrix(x.segment<3>(6 * i + 3))).norm(), kTolerance) << side;
        ++i;
      }
    }
    const double sign[] = {1.0, -1.0};
    int k = 0;
    for (const char* side : {"left", "right"}) {
      const BodyPose& thigh = poses[static_cast<std::size_t>(bodyIndex(v, std::string(side) + ".thigh"))];
      EXPECT_LT((thigh.position - pointOf(poses[0], {0, sign[k++] * (p.y21 + p.y43), 0})).norm(), kTolerance) << side;
    }
  }
}

TEST(HumanoidVisuals, SolesFollowTheParameters) {
  HumanoidMechanism m;
  ASSERT_TRUE(m.setParameter("sole.heel", 0.07));
  const VisualDescription& v = m.visuals();
  const auto& foot = v.bodies[static_cast<std::size_t>(bodyIndex(v, "left.foot"))].shapes;
  ASSERT_FALSE(foot.empty());
  const Shape& sole = foot.back();
  EXPECT_EQ(sole.kind, ShapeKind::box);
  EXPECT_TRUE(sole.sole);
  EXPECT_DOUBLE_EQ(sole.size.x(), 0.15 + 0.07);  // heel to the toe joint x_1413
  EXPECT_DOUBLE_EQ(sole.placement.position.x(), (0.15 - 0.07) / 2);
  JointState j;
  j.q = Eigen::VectorXd::Zero(28);
  std::vector<BodyPose> poses;
  const Outcome o = m.bodyPoses(j, poses);
  EXPECT_FALSE(o);
  EXPECT_NE(o.message.find("29 finite joint positions, got 28"), std::string::npos) << o.message;
}

}  // namespace
}  // namespace mechsim::humanoid_plugin
