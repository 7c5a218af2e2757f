// Gait generator (V2, V3): humanoid.md §9.6 reference numbers, analytic derivatives vs central differences.
#include <gtest/gtest.h>

#include "mechsim/core/error.hpp"
#include "mechsim/humanoid/gait.hpp"
#include "mechsim/test/finite_difference.hpp"

namespace mechsim::test {
namespace {

using namespace humanoid;

TEST(HumanoidGait, ReferenceNumbersR0AndR1) {
  GaitParameters r0;
  r0.mode = GaitMode::R0;
  const Gait g0(r0), g1{GaitParameters{}};
  // humanoid.md §9.6 prints 6 decimals: tolerance half a unit of the last digit.
  EXPECT_NEAR(g0.omega(), 3.640983, 5e-7);
  EXPECT_NEAR(g0.sample(0.0).pelvis.velocity.x(), 1.281733, 5e-7);
  EXPECT_NEAR(g0.sample(0.125).pelvis.position.x(), 0.0, 1e-15);
  EXPECT_NEAR(g0.sample(0.125).pelvis.velocity.x(), 1.159552, 5e-7);
  EXPECT_NEAR(g0.sample(0.25).pelvis.position.x(), 0.15, 1e-14);
  EXPECT_NEAR(g0.sample(0.0).pelvis.acceleration.x(), -1.988514, 5e-7);
  EXPECT_NEAR(g0.sample(0.25).pelvis.acceleration.x(), 1.988514, 5e-7);
  EXPECT_NEAR(g1.sample(0.0).pelvis.velocity.x(), 0.757223, 5e-7);
  EXPECT_NEAR(g1.sample(0.25).pelvis.velocity.x(), 0.524509, 5e-7);
  EXPECT_NEAR(g1.sample(0.5 - 1e-15).pelvis.position.x(), 0.15, 1e-12);
  EXPECT_THROW(g0.sample(0.5), core::InvalidInputError);  // R0 is defined on [0, 0.25] s
  // Ankle cosines: R0 x_a(0) = −0.15, x_a(T) = +0.15 relative to the pelvis; z peak h_f at T.
  const GaitSample a0 = g0.sample(0.0), aT = g0.sample(0.25);
  EXPECT_NEAR(a0.ankle[1].position.x() - a0.pelvis.position.x(), -0.15, 1e-15);
  EXPECT_NEAR(aT.ankle[1].position.x() - aT.pelvis.position.x(), 0.15, 1e-15);
  EXPECT_NEAR(aT.ankle[1].position.z() - 0.085, 0.10, 1e-15);
  EXPECT_NEAR(a0.ankle[1].acceleration.x() - a0.pelvis.acceleration.x(), 23.687051, 5e-6);
  EXPECT_NEAR(a0.ankle[1].acceleration.z(), 7.895684, 5e-7);
  // R1 world: zero swing velocity at lift-off and touch-down, landing on the next foothold.
  const GaitSample b0 = g1.sample(0.0), bT = g1.sample(0.5 - 1e-12);
  EXPECT_LT(b0.ankle[1].velocity.norm(), 1e-15);
  EXPECT_LT(bT.ankle[1].velocity.norm(), 1e-10);
  EXPECT_NEAR(bT.ankle[1].position.x(), 0.3, 1e-12);
  EXPECT_NEAR(b0.ankle[1].acceleration.x(), 11.843525, 5e-7);
  EXPECT_NEAR(g1.sample(0.25).ankle[1].velocity.x(), 1.884956, 5e-7);
  EXPECT_TRUE(b0.stance[0]);
  EXPECT_TRUE(g1.sample(0.5).stance[1]);  // at t = k T_s the stance is that of step k
  // Also at the end point n T_s = 1 s: step 2 (left stance) at τ = 0, the pose continuous with the
  // end of step 1 (the feet and the pelvis where step 1 leaves them; 1e-12 m as above).
  const GaitSample end = g1.sample(1.0), before = g1.sample(1.0 - 1e-12);
  EXPECT_EQ(end.step, 2);
  EXPECT_TRUE(end.stance[0]);
  EXPECT_FALSE(end.stance[1]);
  EXPECT_LT((end.pelvis.position - before.pelvis.position).norm(), 1e-12);
  EXPECT_LT((end.pelvis.velocity - before.pelvis.velocity).norm(), 1e-10);  // |ẍ| 2 m/s² · 1e-12 s, plus round-off
  for (int side = 0; side < 2; ++side)
    EXPECT_LT((end.ankle[side].position - before.ankle[side].position).norm(), 1e-12) << side;
}

TEST(HumanoidGait, AnalyticDerivativesMatchCentralDifferences) {
  for (double pivot : {0.0, 0.2}) {
    for (SwingReference ref : {SwingReference::world, SwingReference::pelvis}) {
      GaitParameters p;
      p.swayPivot = pivot;
      p.swingReference = ref;
      const Gait g(p);
      for (double t : {0.03, 0.2, 0.31, 0.49, 0.55, 0.8, 0.97}) {
        auto pos = [&](double s) {
          const GaitSample x = g.sample(s);
          Eigen::VectorXd r(9);
          r << x.pelvis.position, x.ankle[0].position, x.ankle[1].position;
          return r;
        };
        auto vel = [&](double s) {
          const GaitSample x = g.sample(s);
          Eigen::VectorXd r(9);
          r << x.pelvis.velocity, x.ankle[0].velocity, x.ankle[1].velocity;
          return r;
        };
        const GaitSample x = g.sample(t);
        Eigen::VectorXd v(9), a(9);
        v << x.pelvis.velocity, x.ankle[0].velocity, x.ankle[1].velocity;
        a << x.pelvis.acceleration, x.ankle[0].acceleration, x.ankle[1].acceleration;
        // h = 1e-6 s, O(1) trajectories: truncation ~1e-12·|x'''| ≈ 1e-9, round-off 1e-10.
        EXPECT_LT((centralDifference(pos, t) - v).cwiseAbs().maxCoeff(), 1e-7) << t;
        EXPECT_LT((centralDifference(vel, t) - a).cwiseAbs().maxCoeff(), 1e-7) << t;
      }
    }
  }
}

TEST(HumanoidGait, LateralSwayIsContinuousAndPeriodic) {
  GaitParameters p;
  p.swayPivot = 0.15;
  const Gait g(p);
  const GaitSample before = g.sample(0.5 - 1e-12), after = g.sample(0.5);
  // Position and velocity continuous at the exchange (to the 1e-12 s offset times the rate).
  EXPECT_NEAR(before.pelvis.position.y(), after.pelvis.position.y(), 1e-10);
  EXPECT_NEAR(before.pelvis.velocity.y(), after.pelvis.velocity.y(), 1e-10);
  EXPECT_NEAR(g.sample(0.0).pelvis.position.y(), 0.0, 1e-15);
  // Lateral IPM: ÿ = w² (y − y_pivot), the pivot on the stance side.
  const GaitSample m = g.sample(0.2);
  EXPECT_NEAR(m.pelvis.acceleration.y(), g.omega() * g.omega() * (m.pelvis.position.y() - 0.15), 1e-12);
}

}  // namespace
}  // namespace mechsim::test
