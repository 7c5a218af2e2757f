// The integrator proof: a planar pendulum in Cartesian coordinates (x, y, rod constraint) as a
// ConstrainedSystem, integrated in GGL index-2 form by IDA over 10 s, against the exact period
// 4 √(L/g) K(sin(θ0/2)), energy conservation and the constraints.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "mechsim/core/constraint_projection.hpp"
#include "mechsim/core/dae_integrator.hpp"
#include "mechsim/core/error.hpp"
#include "mechsim/core/ggl_dae.hpp"
#include "mechsim/test/cartesian_pendulum.hpp"
#include "mechsim/test/ggl_jacobian_check.hpp"

namespace mechsim::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

using test::CartesianPendulum;

// Complete elliptic integral of the first kind by the arithmetic-geometric mean:
// K(k) = π / (2 AGM(1, √(1 − k²))), quadratically convergent.
double ellipticK(double k) {
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  while (std::abs(a - b) > 1e-16 * a) {
    const double next = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = next;
  }
  return kPi / (2.0 * a);
}

// Zero of the cubic Hermite interpolant of x between (t0, x0, ẋ0) and (t1, x1, ẋ1), by bisection.
// Interpolation error ≤ Δ⁴/384 max|x''''| ≈ 3e-9 m for Δ = 0.01 s here, i.e. < 1e-9 s in time.
double hermiteZero(double t0, double x0, double d0, double t1, double x1, double d1) {
  const double h = t1 - t0;
  const auto x = [&](double t) {
    const double s = (t - t0) / h, s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * x0 + (s3 - 2 * s2 + s) * h * d0 + (-2 * s3 + 3 * s2) * x1 + (s3 - s2) * h * d1;
  };
  double lo = t0, hi = t1;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((x(mid) > 0) == (x0 > 0) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct PendulumRun {
  std::vector<double> crossings;  // times where x = 0
  double maxConstraintResidual = 0.0, maxRelativeEnergyDrift = 0.0, maxRelativeTensionError = 0.0;
  DaeStatistics statistics;
};

constexpr double kMass = 1.3, kLength = 0.8, kGravity = 9.81, kTheta0 = 2.5;

PendulumRun runPendulum() {
  const CartesianPendulum pendulum(kMass, kLength, kGravity);
  const GglDae dae(pendulum);
  const Eigen::VectorXd u;  // no inputs
  DaeOptions options;
  options.relativeTolerance = 1e-10;
  options.absoluteTolerances = dae.absoluteTolerances(1e-12, 1.0);
  DaeIntegrator integrator(
      dae.size(), [&](double t, ConstVectorRef y, ConstVectorRef yp, VectorRef r) { dae.residual(t, y, yp, u, r); },
      dae.differentialIds(), options);

  // At rest at θ0 from the downward vertical: consistent by construction (Φ = 0, J v = 0).
  const Eigen::Vector2d q0(kLength * std::sin(kTheta0), -kLength * std::cos(kTheta0));
  Eigen::VectorXd y0, yp0;
  dae.consistentValues(0.0, q0, Eigen::Vector2d::Zero(), u, y0, yp0);
  integrator.reinitialize(0.0, y0, yp0);

  PendulumRun run;
  const double e0 = dae.energy(y0);
  const double dt = 0.01;
  double tPrev = 0.0, xPrev = y0[0], xdotPrev = y0[2];
  for (int k = 1; k <= 1000; ++k) {
    const double t = k * dt;
    integrator.advanceTo(t);
    const Eigen::VectorXd& y = integrator.y();
    run.maxConstraintResidual = std::max(run.maxConstraintResidual, dae.constraintResidual(y));
    run.maxRelativeEnergyDrift = std::max(run.maxRelativeEnergyDrift, std::abs(dae.energy(y) - e0) / std::abs(e0));
    // Rod tension from the radial balance, m |v|²/L + m g cos θ with cos θ = −y/L; the multiplier of
    // Φ = ½(r² − L²) is λ = −tension / L.
    const double tension = kMass * (y.segment(2, 2).squaredNorm() - kGravity * y[1]) / kLength;
    run.maxRelativeTensionError =
        std::max(run.maxRelativeTensionError, std::abs(y[4] + tension / kLength) / (kMass * kGravity / kLength));
    if ((y[0] > 0) != (xPrev > 0)) run.crossings.push_back(hermiteZero(tPrev, xPrev, xdotPrev, t, y[0], y[2]));
    tPrev = t, xPrev = y[0], xdotPrev = y[2];
  }
  run.statistics = integrator.statistics();
  return run;
}

TEST(CartesianPendulum, GglJacobianMatchesTheHandDerivedMatrix) {
  // y = (x, y, vx, vy, λ, μ); F = (x' − vx + x μ, y' − vy + y μ, m vx' − x λ, m vy' + m g − y λ,
  // ½(x² + y² − L²), x vx + y vy), so J = ∂F/∂y + cj ∂F/∂y' by hand:
  const CartesianPendulum pendulum(kMass, kLength, kGravity);
  const GglDae dae(pendulum);
  const double x = 0.3, y = -0.74, vx = 1.7, vy = 0.9, lambda = -2.3, mu = 0.05, cj = 1234.5;
  Eigen::VectorXd state(6), rates(6);
  state << x, y, vx, vy, lambda, mu;
  rates << 0.2, -0.1, 3.0, -4.0, 0.0, 0.0;
  Eigen::MatrixXd expected(6, 6);
  expected << cj + mu, 0, -1, 0, 0, x,  //
      0, cj + mu, 0, -1, 0, y,          //
      -lambda, 0, cj * kMass, 0, -x, 0,  //
      0, -lambda, 0, cj * kMass, -y, 0,  //
      x, y, 0, 0, 0, 0,                  //
      vx, vy, x, y, 0, 0;
  Eigen::MatrixXd J;
  const Eigen::VectorXd u;
  dae.jacobian(0.0, cj, state, rates, u, J);
  // Forward differences with δ = √ε max(1, |y_j|): F is at most quadratic in y, so the truncation
  // is δ/2 |∂²F| ≈ 1e-8 and the rounding ε |F + cj δ m| / δ ≈ 1e-7 here.
  EXPECT_LT((J - expected).cwiseAbs().maxCoeff(), 1e-6) << J;
  EXPECT_LT((test::gglJacobianByCentralDifferences(dae, 0.0, cj, state, rates, u) - expected).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(dae.jacobianResidualEvaluations(), 5);  // nq + nv + 1
}

TEST(CartesianPendulum, BaseClassDefaultsMatchClosedForms) {
  const CartesianPendulum pendulum(kMass, kLength, kGravity);
  const Eigen::Vector2d q(0.3, -0.74), v(1.7, 0.9);
  Eigen::MatrixXd M;
  pendulum.massMatrix(q, M);
  // motionResidual is affine in v̇, so the default's differences are exact up to rounding of m g.
  EXPECT_LT((M - kMass * Eigen::Matrix2d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  Eigen::VectorXd jdotV(1);
  pendulum.jacobianRateTimesVelocity(q, v, jdotV);
  // J is linear in q, so the central difference has no truncation error; rounding ~ eps |J| / ε.
  EXPECT_NEAR(jdotV[0], v.squaredNorm(), 1e-9);
}

TEST(CartesianPendulum, GglEntryPointsNameAWrongSizeArgument) {
  // y = (q 2, v 2, λ 1, μ 1): six entries; the pendulum has no inputs.
  const CartesianPendulum pendulum(kMass, kLength, kGravity);
  const GglDae dae(pendulum);
  const Eigen::VectorXd y = Eigen::VectorXd::Zero(6), shortY = Eigen::VectorXd::Zero(5), none, oneInput(1);
  Eigen::VectorXd r(6), vdot, lambda, y0, yp0;
  Eigen::MatrixXd J;
  const auto message = [](const std::function<void()>& call) {
    try {
      call();
    } catch (const InvalidInputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([&] { dae.residual(0.0, shortY, y, none, r); }), "GglDae::residual: y has size 5, expected 6");
  EXPECT_EQ(message([&] { dae.residual(0.0, y, y, oneInput, r); }), "GglDae::residual: u has size 1, expected 0");
  EXPECT_EQ(message([&] { dae.jacobian(0.0, 1.0, y, shortY, none, J); }), "GglDae::jacobian: yp has size 5, expected 6");
  EXPECT_EQ(message([&] { dae.accelerations(0.0, shortY.head(3), y.head(2), none, vdot, lambda); }),
            "GglDae::accelerations: q has size 3, expected 2");
  EXPECT_EQ(message([&] { dae.consistentValues(0.0, y.head(2), y.head(1), none, y0, yp0); }),
            "GglDae::consistentValues: v has size 1, expected 2");
}

TEST(CartesianPendulum, GglLayoutAndConsistentValuesOfAMovingState) {
  const CartesianPendulum pendulum(kMass, kLength, kGravity);
  const GglDae dae(pendulum);
  ASSERT_EQ(dae.size(), 6);  // (x, y, vx, vy, λ, μ)
  EXPECT_EQ(dae.differentialIds(), (Eigen::VectorXd(6) << 1, 1, 1, 1, 0, 0).finished());
  EXPECT_EQ(dae.absoluteTolerances(1e-9, 2.0), (Eigen::VectorXd(6) << 1e-9, 1e-9, 1e-9, 1e-9, 2.0, 2.0).finished());
  // On the rod, moving tangentially at 3 m/s: Φ = 0 and J v = 0 up to rounding.
  const double theta = 0.9;
  const Eigen::Vector2d q(kLength * std::sin(theta), -kLength * std::cos(theta));
  const Eigen::Vector2d v = 3.0 * Eigen::Vector2d(std::cos(theta), std::sin(theta));
  Eigen::VectorXd y, yp, r(6);
  dae.consistentValues(0.0, q, v, Eigen::VectorXd(), y, yp);
  EXPECT_LT(dae.constraintResidual(y), 1e-15);
  dae.residual(0.0, y, yp, Eigen::VectorXd(), r);
  // The default J̇ v is a central difference (exact here up to rounding ~1e-10 of |v|² = 9), which
  // bounds how well v̇ and λ satisfy the residual.
  EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-9);
  // Centripetal acceleration |v|²/L towards the pivot plus the tangential part of gravity.
  const Eigen::Vector2d inward = -q / kLength, tangent(std::cos(theta), std::sin(theta));
  EXPECT_NEAR(yp.segment(2, 2).dot(inward), v.squaredNorm() / kLength, 1e-9);
  EXPECT_NEAR(yp.segment(2, 2).dot(tangent), -kGravity * std::sin(theta), 1e-9);
  EXPECT_NEAR(dae.energy(y), 0.5 * kMass * 9.0 + kMass * kGravity * q[1], 1e-14);
}

TEST(CartesianPendulum, ConvergedDriftMultiplierSolvesTheKinematicRows) {
  const CartesianPendulum pendulum(kMass, kLength, kGravity);
  const GglDae dae(pendulum);
  const double theta = 0.4;
  const Eigen::Vector2d q(kLength * std::sin(theta), -kLength * std::cos(theta));
  const Eigen::Vector2d v = 2.0 * Eigen::Vector2d(std::cos(theta), std::sin(theta));
  Eigen::VectorXd y, yp, r(6);
  dae.consistentValues(0.0, q, v, Eigen::VectorXd(), y, yp);
  EXPECT_LT(dae.convergedDriftMultiplier(y, yp).cwiseAbs().maxCoeff(), 1e-15);  // q̇ = G v exactly
  // q̇ = G v − Φ_qᵀ μ0 makes F_q = 0 with μ = μ0, whatever the μ stored in y; rounding ~ eps·|v|/L.
  const double mu0 = 3e-7;
  yp.head(2) = v - q * mu0;  // Φ_qᵀ = q
  y[5] = 0.25;
  EXPECT_NEAR(dae.convergedDriftMultiplier(y, yp)[0], mu0, 1e-15);
}

TEST(CartesianPendulum, AccelerationsAtRestAreGravityAlongTheTangent) {
  const CartesianPendulum pendulum(kMass, kLength, kGravity);
  const GglDae dae(pendulum);
  const Eigen::Vector2d q(kLength * std::sin(kTheta0), -kLength * std::cos(kTheta0));
  Eigen::VectorXd vdot, lambda;
  dae.accelerations(0.0, q, Eigen::Vector2d::Zero(), Eigen::VectorXd(), vdot, lambda);
  // At rest: tangential acceleration g sin θ0 along (−cos θ0, −sin θ0); the radial balance
  // 0 = −m g y + L² λ gives λ = −m g cos θ0 / L.
  const Eigen::Vector2d expected = kGravity * std::sin(kTheta0) * Eigen::Vector2d(-std::cos(kTheta0), -std::sin(kTheta0));
  EXPECT_LT((vdot - expected).cwiseAbs().maxCoeff(), 1e-13);  // a 3×3 LU solve of O(10) values
  EXPECT_NEAR(lambda[0], -kMass * kGravity * std::cos(kTheta0) / kLength, 1e-13);
}

// A drifted state projected back: the nearest point of the circle, q L / |q| (by hand: the least-norm
// Gauss-Newton steps move q along itself), and v without its radial part, v - q (q.v) / |q|^2. To
// 1e-15: a few roundings of numbers of order 1.
TEST(CartesianPendulum, DriftedStateIsProjectedOntoTheRodAndItsTangent) {
  const CartesianPendulum p(1.0, 0.8, 9.81);
  Eigen::VectorXd q(2), v(2);
  q << 0.48 * (1 + 3e-3), -0.64 * (1 + 3e-3);  // 3e-3 off the rod, more than any integrator drifts
  v << 0.9, 0.7;
  const Eigen::VectorXd q0 = q, v0 = v;
  projectOntoConstraints(p, q, v);
  const Eigen::VectorXd qExpected = 0.8 * q0 / q0.norm();
  const Eigen::VectorXd vExpected = v0 - qExpected * qExpected.dot(v0) / qExpected.squaredNorm();
  EXPECT_NEAR((q - qExpected).norm(), 0.0, 1e-15);
  EXPECT_NEAR((v - vExpected).norm(), 0.0, 1e-15);
  // A consistent state stays where it is.
  const Eigen::VectorXd q1 = q, v1 = v;
  projectOntoConstraints(p, q, v);
  EXPECT_NEAR((q - q1).norm(), 0.0, 1e-16);
  EXPECT_NEAR((v - v1).norm(), 0.0, 1e-16);
  Eigen::VectorXd wrong(3);
  EXPECT_THROW(projectOntoConstraints(p, wrong, v), InvalidInputError);
}

TEST(CartesianPendulum, LargeSwingOverTenSecondsMatchesTheExactPeriod) {
  const PendulumRun run = runPendulum();
  const double exactPeriod = 4.0 * std::sqrt(kLength / kGravity) * ellipticK(std::sin(kTheta0 / 2));
  // Acceptance figures (over 10 s).
  EXPECT_LT(run.maxConstraintResidual, 1e-8);
  EXPECT_LT(run.maxRelativeEnergyDrift, 1e-6);
  ASSERT_GE(run.crossings.size(), 4u) << "expected a crossing every half period (" << exactPeriod / 2 << " s)";
  // Consecutive crossings of x = 0 are half a period apart; the first is a quarter period in.
  EXPECT_NEAR(run.crossings.front(), exactPeriod / 4, 1e-6 * exactPeriod);
  for (std::size_t i = 2; i < run.crossings.size(); ++i) {
    const double period = run.crossings[i] - run.crossings[i - 2];
    EXPECT_NEAR(period / exactPeriod, 1.0, 1e-6) << "period ending at crossing " << i;
  }
  // λ is outside the error test and its Newton tolerance is loose (absoluteTolerances(·, 1.0)), so it
  // is only held to 1e-5 of m g / L (measured: 4e-6): enough to show it is the physical tension.
  EXPECT_LT(run.maxRelativeTensionError, 1e-5);
  std::printf("pendulum: period %.12f s (exact %.12f), constraint %.3g, energy drift %.3g, tension %.3g, "
              "steps %ld, residuals %ld, jacobians %ld\n",
              (run.crossings.back() - run.crossings.front()) / (0.5 * (run.crossings.size() - 1)), exactPeriod,
              run.maxConstraintResidual, run.maxRelativeEnergyDrift, run.maxRelativeTensionError, run.statistics.steps,
              run.statistics.residualEvaluations, run.statistics.jacobianEvaluations);
}

}  // namespace
}  // namespace mechsim::core
