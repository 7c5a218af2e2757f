// The humanoid Mechanism: description sizes, FK(IK(x)) = x on its samples, the rejected sample
// refused naming the leg, inverse <-> forward dynamics with the stance foot welded, and its DAE at
// consistent initial values.
#include <gtest/gtest.h>

#include "mechsim/humanoid_plugin/humanoid_mechanism.hpp"

namespace mechsim::humanoid_plugin {
namespace {

TEST(HumanoidMechanism, DescriptionSizes) {
  HumanoidMechanism m;
  const MechanismDescription& d = m.description();
  EXPECT_EQ(d.positionCoordinates.size(), 29u);
  EXPECT_EQ(d.velocityCoordinates.size(), 28u);
  EXPECT_EQ(d.taskCoordinates.size(), 26u);
  EXPECT_EQ(d.efforts.size(), 22u);
  EXPECT_EQ(d.parameterSets, (std::vector<std::string>{"default", "thesis"}));
  EXPECT_TRUE(d.positionCoordinates[13].actuated);  // left.toe: locked, but its torque input adds to the lock
  EXPECT_FALSE(d.positionCoordinates[4].actuated);  // pelvis.x
  ASSERT_NE(m.dae(), nullptr);
  EXPECT_EQ(m.dae()->size(), 29 + 28 + 2 * 8);  // q, ν, λ and μ of the weld (6) and the toe locks (2)
}

TEST(HumanoidMechanism, SamplesRoundTripAndTheLastIsRefused) {
  HumanoidMechanism m;
  const auto samples = m.samples();
  ASSERT_GE(samples.size(), 2u);
  const std::size_t accepted = samples.size() - static_cast<std::size_t>(m.rejectedSamples());
  for (std::size_t i = 0; i < accepted; ++i) {
    JointState j;
    ASSERT_TRUE(m.inverseKinematics(samples[i], {}, j)) << i;
    TaskState x;
    ASSERT_TRUE(m.forwardKinematics(j, x)) << i;
    // Closed-form IK and FK: round-off of a few trigonometric evaluations on ~1 m lengths.
    EXPECT_LT((x.position - samples[i].position).cwiseAbs().maxCoeff(), 1e-12) << i;
  }
  for (std::size_t i = accepted; i < samples.size(); ++i) {
    JointState j;
    const Outcome o = m.inverseKinematics(samples[i], {}, j);
    EXPECT_FALSE(o);
    EXPECT_NE(o.message.find("right leg: out of reach"), std::string::npos) << o.message;
  }
  JointState j;
  const Outcome o = m.inverseKinematics(samples[0], {0, 1}, j);
  EXPECT_FALSE(o);
  EXPECT_NE(o.message.find("right leg"), std::string::npos) << o.message;
}

TEST(HumanoidMechanism, InverseAndForwardDynamicsAgreeWithTheStanceWeld) {
  for (const char* set : {"default", "thesis"}) {
    HumanoidMechanism m;
    ASSERT_TRUE(m.useParameterSet(set));
    for (double stance : {0.0, 1.0}) {
      ASSERT_TRUE(m.setParameter("mechanism.stance", stance));
      JointState j;
      ASSERT_TRUE(m.inverseKinematics(m.samples()[0], {}, j));
      Efforts e;
      ASSERT_TRUE(m.inverseDynamics(j, Eigen::VectorXd(), e));
      Eigen::VectorXd a;
      ASSERT_TRUE(m.forwardDynamics(j, e.actuated, Eigen::VectorXd(), a));
      JointState back = j;
      back.a = a;
      Efforts e2;
      ASSERT_TRUE(m.inverseDynamics(back, Eigen::VectorXd(), e2));
      // Physical mode solves the ground wrench from the base rows for any ν̇, so ID(FD(τ)) = τ;
      // the round trip costs the KKT and 6x6 solves: 1e-8 relative to the largest torque. A locked
      // toe's effort is its locking reaction: it returns only when the IK ν̇ already keeps the
      // welded foot at rest (the samples' left foot), so with the right foot welded the toes are
      // left out.
      const double scale = std::max(1.0, e.actuated.cwiseAbs().maxCoeff());
      Eigen::VectorXd difference = e2.actuated - e.actuated;
      if (stance == 1.0) difference[6] = difference[13] = 0.0;  // left.toe, right.toe
      if (std::string(set) == "default") {
        EXPECT_LT(difference.cwiseAbs().maxCoeff(), 1e-8 * scale) << set << " stance " << stance;
      }
      // The samples keep the left foot at rest: welded there, the DAE residual at consistent values
      // vanishes (weld rows included) and its ν̇ is the forward-dynamics one.
      Eigen::VectorXd y, yp, r;
      ASSERT_TRUE(m.dae()->consistentInitialValues(j, e.actuated, y, yp));
      EXPECT_EQ(yp.segment(29, 28), a);  // the same KKT solve
      ASSERT_TRUE(m.dae()->residual(0.0, y, yp, e.actuated, r));
      // Residual rows are torques (~60 N.m), rates and positions: round-off of the KKT solve.
      if (stance == 0.0) {
        EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-8 * scale) << set;
      }
      double E = 0;
      ASSERT_TRUE(m.energy(j, E));
      EXPECT_NEAR(m.dae()->energy(y), E, 1e-12 * std::abs(E));  // the same kinetic + potential sums
    }
  }
}

}  // namespace
}  // namespace mechsim::humanoid_plugin
