// sdk::GglDaeModel on the Cartesian pendulum: consistent values against the pendulum's hand-derived
// accelerations and rod force, the drift-multiplier scaling (the residual sees μ, y holds s μ), a
// derived model that maps its own joint coordinate (the angle) onto the system's, and the size
// errors naming the call, the argument and both sizes.
#include <gtest/gtest.h>

#include <cmath>

#include "mechsim/core/error.hpp"
#include "mechsim/sdk/ggl_dae_model.hpp"
#include "mechsim/test/cartesian_pendulum.hpp"

namespace mechsim {
namespace {

constexpr double kMass = 2.0, kLength = 0.5, kGravity = 9.81;
// y = (x, y, vx, vy, λ, μ)
constexpr int kLambda = 4, kMu = 5;

sdk::GglDaeOptions scaledBy(double s) {
  sdk::GglDaeOptions o;
  o.driftMultiplierScale = s;
  return o;
}

JointState horizontalSwinging(double speed) {
  JointState joints;
  joints.q = Eigen::Vector2d(kLength, 0.0);
  joints.v = Eigen::Vector2d(0.0, speed);
  return joints;
}

TEST(GglDaeModel, ConsistentValuesHaveThePendulumsAccelerationAndRodForce) {
  const test::CartesianPendulum pendulum(kMass, kLength, kGravity);
  const sdk::GglDaeModel dae(pendulum);
  const double w = 3.0;  // m/s along y at the horizontal position
  Eigen::VectorXd y, yp;
  ASSERT_TRUE(dae.consistentInitialValues(horizontalSwinging(w), Eigen::VectorXd(), y, yp));
  JointState joints;
  ASSERT_TRUE(dae.jointState(y, yp, joints));
  // By hand: the rod pulls towards the pivot with m w²/L, gravity pulls down, so a = (−w²/L, −g);
  // the rod force Φ_qᵀ λ = λ (L, 0) has magnitude m w²/L, i.e. |λ| = m w²/L².
  EXPECT_NEAR(joints.a[0], -w * w / kLength, 1e-12);
  EXPECT_NEAR(joints.a[1], -kGravity, 1e-12);
  EXPECT_NEAR(std::abs(y[kLambda]), kMass * w * w / (kLength * kLength), 1e-10);
  Eigen::VectorXd r;
  ASSERT_TRUE(dae.residual(0.0, y, yp, Eigen::VectorXd(), r));
  EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(GglDaeModel, ScaledDriftMultiplierIsUnscaledBeforeTheResidual) {
  const test::CartesianPendulum pendulum(kMass, kLength, kGravity);
  const double s = 1e-4;
  const sdk::GglDaeModel plain(pendulum), scaled(pendulum, scaledBy(s));
  Eigen::VectorXd y, yp;
  ASSERT_TRUE(plain.consistentInitialValues(horizontalSwinging(1.0), Eigen::VectorXd(), y, yp));
  y[kMu] = 0.25;  // a drift correction away from its exact value 0, which the residual must see
  Eigen::VectorXd yScaled = y;
  yScaled[kMu] = s * y[kMu];
  Eigen::VectorXd r, rScaled;
  ASSERT_TRUE(plain.residual(0.0, y, yp, Eigen::VectorXd(), r));
  ASSERT_TRUE(scaled.residual(0.0, yScaled, yp, Eigen::VectorXd(), rScaled));
  EXPECT_GT(r.cwiseAbs().maxCoeff(), 0.1);  // μ = 0.25 does show in the position rows
  EXPECT_LT((r - rScaled).cwiseAbs().maxCoeff(), 1e-15);

  Eigen::VectorXd y0, yp0, y0Scaled, yp0Scaled;
  ASSERT_TRUE(plain.consistentInitialValues(horizontalSwinging(1.0), Eigen::VectorXd(), y0, yp0));
  ASSERT_TRUE(scaled.consistentInitialValues(horizontalSwinging(1.0), Eigen::VectorXd(), y0Scaled, yp0Scaled));
  EXPECT_EQ(y0.head(kMu), y0Scaled.head(kMu));
  EXPECT_EQ(y0Scaled[kMu], s * y0[kMu]);
  EXPECT_THROW(sdk::GglDaeModel(pendulum, scaledBy(0.0)), core::InvalidInputError);
}

// The pendulum seen through its angle θ from the downward vertical: (x, y) = L (sin θ, −cos θ).
class AnglePendulum final : public sdk::GglDaeModel {
 public:
  explicit AnglePendulum(const test::CartesianPendulum& p) : GglDaeModel(p) {}

 private:
  void systemState(const JointState& joints, Eigen::VectorXd& q, Eigen::VectorXd& v) const override {
    const double theta = joints.q[0], rate = joints.v[0];
    q = kLength * Eigen::Vector2d(std::sin(theta), -std::cos(theta));
    v = kLength * rate * Eigen::Vector2d(std::cos(theta), std::sin(theta));
  }
  void jointStateOf(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& vdot,
                    JointState& joints) const override {
    const Eigen::Vector2d tangent(-q[1] / kLength, q[0] / kLength);  // (cos θ, sin θ)
    joints.q = Eigen::VectorXd::Constant(1, std::atan2(q[0], -q[1]));
    joints.v = Eigen::VectorXd::Constant(1, tangent.dot(v) / kLength);
    joints.a = Eigen::VectorXd::Constant(1, tangent.dot(vdot) / kLength);
  }
};

TEST(GglDaeModel, DerivedJointCoordinatesRoundTripAndGiveThePendulumEquation) {
  const test::CartesianPendulum pendulum(kMass, kLength, kGravity);
  const AnglePendulum dae(pendulum);
  JointState start;
  start.q = Eigen::VectorXd::Constant(1, 0.7);
  start.v = Eigen::VectorXd::Constant(1, -1.3);
  Eigen::VectorXd y, yp;
  ASSERT_TRUE(dae.consistentInitialValues(start, Eigen::VectorXd(), y, yp));
  JointState back;
  ASSERT_TRUE(dae.jointState(y, yp, back));
  EXPECT_NEAR(back.q[0], 0.7, 1e-14);
  EXPECT_NEAR(back.v[0], -1.3, 1e-14);
  EXPECT_NEAR(back.a[0], -kGravity / kLength * std::sin(0.7), 1e-12);  // θ̈ = −(g/L) sin θ
}

TEST(GglDaeModel, WrongSizesNameTheCallTheArgumentAndBothSizes) {
  const test::CartesianPendulum pendulum(kMass, kLength, kGravity);
  const sdk::GglDaeModel dae(pendulum);
  JointState joints = horizontalSwinging(1.0);
  joints.q = Eigen::Vector3d(kLength, 0.0, 0.0);
  Eigen::VectorXd y, yp, r;
  const Outcome initial = dae.consistentInitialValues(joints, Eigen::VectorXd(), y, yp);
  EXPECT_FALSE(initial);
  EXPECT_EQ(initial.message, "consistentInitialValues: q has 3 entries, expected 2");
  const Outcome inputs = dae.consistentInitialValues(horizontalSwinging(1.0), Eigen::VectorXd::Zero(1), y, yp);
  EXPECT_EQ(inputs.message, "consistentInitialValues: u has 1 entries, expected 0");
  const Outcome residual = dae.residual(0.0, Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(6), Eigen::VectorXd(), r);
  EXPECT_FALSE(residual);
  EXPECT_EQ(residual.message, "residual: y has 5 entries, expected 6");
}

}  // namespace
}  // namespace mechsim
