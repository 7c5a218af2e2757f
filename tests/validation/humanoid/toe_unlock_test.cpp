// V38: unlocking a toe adds no coordinate (still 29 positions, 28 velocities): it removes its lock
// row from the constraints, and with it one λ and one μ of the DAE. Counting checks are exact.
#include <gtest/gtest.h>

#include "humanoid_test_util.hpp"
#include "mechsim/core/ggl_dae.hpp"
#include "mechsim/humanoid/humanoid_system.hpp"

namespace mechsim::test {
namespace {

using namespace humanoid;

TEST(HumanoidToes, UnlockingAToeRemovesItsLockRowAndMultiplierOnly) {
  std::mt19937 rng(38);
  const Eigen::VectorXd q = randomHumanoidState(rng);
  for (bool leftLocked : {true, false}) {
    HumanoidParameters p = HumanoidParameters::defaults();
    p.set("left.toe.locked", leftLocked ? 1.0 : 0.0);
    const HumanoidModel model(p);
    EXPECT_EQ(model.tree().nq(), kNq);
    EXPECT_EQ(model.tree().nv(), kNv);
    HumanoidSystem system(model);
    EXPECT_EQ(system.positionSize(), 29);
    EXPECT_EQ(system.velocitySize(), 28);
    EXPECT_EQ(system.inputSize(), 22);  // the toe keeps its torque input
    const int locks = leftLocked ? 2 : 1;
    EXPECT_EQ(system.lockedToes(), locks);
    system.setSupport(std::nullopt, WeldTarget{});
    EXPECT_EQ(system.constraintSize(), locks);  // flight: the toe locks only
    Eigen::MatrixXd phiQ, J;
    system.constraintJacobians(q, phiQ, J);
    ASSERT_EQ(J.rows(), locks);
    const int leftToe = model.leg(Side::left).v0 + 6, rightToe = model.leg(Side::right).v0 + 6;
    // Each lock row is the unit row of its toe rate; an unlocked toe's column is empty.
    EXPECT_EQ(J.col(leftToe).cwiseAbs().sum(), leftLocked ? 1.0 : 0.0);
    EXPECT_EQ(J.col(rightToe).cwiseAbs().sum(), 1.0);
    EXPECT_EQ(J.cwiseAbs().sum(), static_cast<double>(locks));
    // In stance (the right foot welded where it is): the 6 weld rows plus the locks.
    system.setSupport(Side::right, WeldTarget{});
    EXPECT_EQ(system.constraintSize(), 6 + locks);
    core::GglDae dae(system);
    EXPECT_EQ(dae.size(), 29 + 28 + 2 * (6 + locks));  // y = [q; ν; λ; μ]
  }
}

}  // namespace
}  // namespace mechsim::test
