// DaeIntegrator on small problems with exact solutions, and its error paths: failing and
// recoverable residuals, out-of-order calls, wrong sizes, statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mechsim/core/dae_integrator.hpp"

namespace mechsim::core {
namespace {

// y0' = −y0 (differential), 0 = y1 − 2 y0 (algebraic): y0 = e^{−t}, y1 = 2 e^{−t}.
void decayResidual(double, ConstVectorRef y, ConstVectorRef yp, VectorRef r) {
  r[0] = yp[0] + y[0];
  r[1] = y[1] - 2.0 * y[0];
}

const Eigen::Vector2d kIds(1.0, 0.0);

Eigen::Vector2d exactDecay(double t) { return {std::exp(-t), 2.0 * std::exp(-t)}; }

DaeOptions tightOptions() {
  DaeOptions options;
  options.relativeTolerance = 1e-10;
  options.absoluteTolerance = 1e-12;
  return options;
}

TEST(DaeIntegrator, IntegratesDecayToTheExactSolutionAndStopsAtEachPoint) {
  double latestResidualTime = 0.0;
  double tout = 0.0;
  bool steppedPast = false;
  DaeIntegrator integrator(
      2,
      [&](double t, ConstVectorRef y, ConstVectorRef yp, VectorRef r) {
        steppedPast |= t > tout + 1e-12 * tout;
        latestResidualTime = std::max(latestResidualTime, t);
        decayResidual(t, y, yp, r);
      },
      kIds, tightOptions());
  integrator.reinitialize(0.0, exactDecay(0.0), Eigen::Vector2d(-1.0, 0.0));
  for (int k = 1; k <= 20; ++k) {
    tout = 0.25 * k;
    integrator.advanceTo(tout);
    EXPECT_EQ(integrator.time(), tout);
    // BDF global error ≈ a few × rtol per unit time: 1e-8 relative bounds it over 5 s.
    EXPECT_LT((integrator.y() - exactDecay(tout)).cwiseAbs().maxCoeff(), 1e-8 * std::exp(-tout)) << tout;
    EXPECT_NEAR(integrator.yp()[0], -std::exp(-tout), 1e-7 * std::exp(-tout)) << tout;
  }
  EXPECT_FALSE(steppedPast) << "a residual was evaluated beyond the communication point";
  EXPECT_LE(latestResidualTime, 5.0);
}

TEST(DaeIntegrator, AHorizonLetsItStepPastOutputsAndInterpolate) {
  double latestResidualTime = 0.0;
  DaeIntegrator integrator(
      2,
      [&](double t, ConstVectorRef y, ConstVectorRef yp, VectorRef r) {
        latestResidualTime = std::max(latestResidualTime, t);
        decayResidual(t, y, yp, r);
      },
      kIds, tightOptions());
  integrator.reinitialize(0.0, exactDecay(0.0), Eigen::Vector2d(-1.0, 0.0));
  EXPECT_THROW(integrator.advanceTo(0.5, 0.25), InvalidInputError);
  // Interpolation is of the method's order, so the stepping bound (1e-8 relative) still holds.
  const auto expectExact = [&](double t) {
    EXPECT_EQ(integrator.time(), t);
    EXPECT_LT((integrator.y() - exactDecay(t)).cwiseAbs().maxCoeff(), 1e-8 * std::exp(-t)) << t;
  };
  for (int k = 1; k <= 10; ++k) {
    integrator.advanceTo(0.1 * k, 2.0);
    expectExact(0.1 * k);
  }
  EXPECT_GT(latestResidualTime, 1.0);  // it stepped past the last output ...
  EXPECT_LE(latestResidualTime, 2.0);  // ... but not past the horizon
  // A plain call behind IDA's own time only interpolates back; a later one steps on to its time.
  integrator.advanceTo(1.0 + 0.5 * (latestResidualTime - 1.0));
  expectExact(1.0 + 0.5 * (latestResidualTime - 1.0));
  integrator.advanceTo(2.5);
  expectExact(2.5);
}

TEST(DaeIntegrator, AnalyticJacobianGivesTheSameSolution) {
  DaeIntegrator integrator(2, decayResidual, kIds, tightOptions(),
                           [](double, double cj, ConstVectorRef, ConstVectorRef, Eigen::MatrixXd& J) {
                             J << 1.0 + cj, 0.0, -2.0, 1.0;  // ∂F/∂y + cj ∂F/∂y'
                           });
  integrator.reinitialize(0.0, exactDecay(0.0), Eigen::Vector2d(-1.0, 0.0));
  integrator.advanceTo(2.0);
  EXPECT_LT((integrator.y() - exactDecay(2.0)).cwiseAbs().maxCoeff(), 1e-8 * std::exp(-2.0));
  EXPECT_GT(integrator.statistics().jacobianEvaluations, 0);
}

TEST(DaeIntegrator, VectorTolerancesAreAccepted) {
  DaeOptions options = tightOptions();
  options.absoluteTolerances = Eigen::Vector2d(1e-12, 1e-12);
  DaeIntegrator integrator(2, decayResidual, kIds, options);
  integrator.reinitialize(0.0, exactDecay(0.0), Eigen::Vector2d(-1.0, 0.0));
  integrator.advanceTo(1.0);
  EXPECT_LT((integrator.y() - exactDecay(1.0)).cwiseAbs().maxCoeff(), 1e-8);

  options.absoluteTolerances = Eigen::Vector3d::Constant(1e-12);
  EXPECT_THROW(DaeIntegrator(2, decayResidual, kIds, options), InvalidInputError);
}

TEST(DaeIntegrator, CorrectInitialValuesFixesAlgebraicPartAndDerivatives) {
  DaeIntegrator integrator(2, decayResidual, kIds, tightOptions());
  integrator.reinitialize(0.0, Eigen::Vector2d(3.0, 0.0), Eigen::Vector2d::Zero());  // y1, y0' wrong
  integrator.correctInitialValues(0.1);
  // IDACalcIC solves the 2×2 linear system by Newton to its tolerance: 1e-10 relative to y0 = 3.
  EXPECT_EQ(integrator.y()[0], 3.0);  // differential y is kept
  EXPECT_NEAR(integrator.y()[1], 6.0, 3e-10);
  EXPECT_NEAR(integrator.yp()[0], -3.0, 3e-10);
  integrator.advanceTo(1.0);
  EXPECT_LT((integrator.y() - 3.0 * exactDecay(1.0)).cwiseAbs().maxCoeff(), 3e-8);
}

TEST(DaeIntegrator, ThrowingResidualGivesDaeErrorNamingTheTime) {
  DaeIntegrator integrator(
      2,
      [](double t, ConstVectorRef y, ConstVectorRef yp, VectorRef r) {
        if (t > 0.5) throw InvalidInputError("leg 3 left its workspace");
        decayResidual(t, y, yp, r);
      },
      kIds, tightOptions());
  integrator.reinitialize(0.0, exactDecay(0.0), Eigen::Vector2d(-1.0, 0.0));
  try {
    integrator.advanceTo(1.0);
    FAIL() << "the residual throws beyond t = 0.5";
  } catch (const DaeError& e) {
    const std::string message = e.what();
    EXPECT_GT(e.time(), 0.5);
    EXPECT_LE(e.time(), 1.0);
    EXPECT_NE(message.find("leg 3 left its workspace"), std::string::npos) << message;
    EXPECT_NE(message.find("the residual failed at t = "), std::string::npos) << message;
    EXPECT_NE(message.find("IDASolve"), std::string::npos) << message;
  }
}

TEST(DaeIntegrator, RecoverableResidualErrorOnlyShrinksTheStep) {
  bool refused = false;
  DaeIntegrator integrator(
      2,
      [&](double t, ConstVectorRef y, ConstVectorRef yp, VectorRef r) {
        if (t > 0.3 && !refused) {
          refused = true;  // once: IDA retries with a smaller step
          throw RecoverableResidualError("trial point outside the domain");
        }
        decayResidual(t, y, yp, r);
      },
      kIds, tightOptions());
  integrator.reinitialize(0.0, exactDecay(0.0), Eigen::Vector2d(-1.0, 0.0));
  integrator.advanceTo(1.0);
  EXPECT_TRUE(refused);
  EXPECT_LT((integrator.y() - exactDecay(1.0)).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(DaeIntegrator, PersistentNonFiniteResidualFails) {
  DaeIntegrator integrator(
      2,
      [](double t, ConstVectorRef y, ConstVectorRef yp, VectorRef r) {
        decayResidual(t, y, yp, r);
        if (t > 0.5) r[0] = std::nan("");
      },
      kIds, tightOptions());
  integrator.reinitialize(0.0, exactDecay(0.0), Eigen::Vector2d(-1.0, 0.0));
  try {
    integrator.advanceTo(1.0);
    FAIL() << "a NaN residual cannot be integrated";
  } catch (const DaeError& e) {
    EXPECT_NE(std::string(e.what()).find("IDASolve failed at t = "), std::string::npos) << e.what();
    EXPECT_LE(e.time(), 0.5 + 1e-9);  // IDA's last good time, before the NaN region
  }
}

TEST(DaeIntegrator, RefusesOutOfOrderCallsAndWrongSizes) {
  DaeIntegrator integrator(2, decayResidual, kIds, tightOptions());
  integrator.reinitialize(0.0, exactDecay(0.0), Eigen::Vector2d(-1.0, 0.0));
  integrator.advanceTo(0.5);
  EXPECT_THROW(integrator.advanceTo(0.25), InvalidInputError);
  const Eigen::VectorXd before = integrator.y();
  integrator.advanceTo(0.5);  // the current time: nothing to do
  EXPECT_EQ(integrator.y(), before);
  EXPECT_THROW(integrator.reinitialize(0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), InvalidInputError);
  EXPECT_THROW(integrator.reinitialize(0.0, Eigen::Vector2d(std::nan(""), 0.0), Eigen::Vector2d::Zero()),
               InvalidInputError);
  EXPECT_THROW(DaeIntegrator(2, decayResidual, Eigen::Vector3d::Ones()), InvalidInputError);
  EXPECT_THROW(DaeIntegrator(0, decayResidual, Eigen::VectorXd()), InvalidInputError);
}

TEST(DaeIntegrator, ReinitializeRestartsFromANewState) {
  DaeIntegrator integrator(2, decayResidual, kIds, tightOptions());
  integrator.reinitialize(0.0, exactDecay(0.0), Eigen::Vector2d(-1.0, 0.0));
  integrator.advanceTo(1.0);
  // An input change at t = 1: restart from y0 = 5 (consistent: y1 = 10, y0' = −5).
  integrator.reinitialize(1.0, Eigen::Vector2d(5.0, 10.0), Eigen::Vector2d(-5.0, 0.0));
  integrator.advanceTo(2.0);
  EXPECT_LT((integrator.y() - 5.0 * exactDecay(1.0)).cwiseAbs().maxCoeff(), 5e-8);
}

TEST(DaeIntegrator, StatisticsArePopulated) {
  DaeIntegrator integrator(2, decayResidual, kIds, tightOptions());
  integrator.reinitialize(0.0, exactDecay(0.0), Eigen::Vector2d(-1.0, 0.0));
  integrator.advanceTo(3.0);
  const DaeStatistics s = integrator.statistics();
  EXPECT_GT(s.steps, 10);  // 3 s at rtol 1e-10 takes far more than 10 BDF steps
  EXPECT_GE(s.residualEvaluations, s.steps);
  EXPECT_GT(s.jacobianEvaluations, 0);
  EXPECT_GE(s.nonlinearIterations, s.steps);
  EXPECT_GE(s.lastOrder, 1);
  EXPECT_LE(s.lastOrder, 5);
  EXPECT_GT(s.lastStepSize, 0.0);
  EXPECT_EQ(s.reinitializations, 1);
  EXPECT_EQ(s.jacobianResidualEvaluations, 2 * s.jacobianEvaluations);  // n = 2 difference quotients each
  EXPECT_LE(s.linearSolverSetups, s.jacobianEvaluations);
}

TEST(DaeIntegrator, StatisticsAddUpOverReinitializations) {
  DaeIntegrator integrator(2, decayResidual, kIds, tightOptions());
  integrator.reinitialize(0.0, exactDecay(0.0), Eigen::Vector2d(-1.0, 0.0));
  integrator.advanceTo(1.0);
  const DaeStatistics first = integrator.statistics();
  integrator.reinitialize(1.0, exactDecay(1.0), -exactDecay(1.0).cwiseProduct(kIds));
  EXPECT_EQ(integrator.statistics().steps, first.steps);  // IDAReInit zeroes IDA's own counters
  integrator.advanceTo(2.0);
  const DaeStatistics both = integrator.statistics();
  EXPECT_GT(both.steps, first.steps);
  EXPECT_GT(both.residualEvaluations, first.residualEvaluations);
  EXPECT_EQ(both.reinitializations, 2);
}

TEST(DaeIntegrator, JacobianReuseAcceptsOnlyAFraction) {
  for (double change : {-0.1, 1.0, std::nan("")}) {
    DaeOptions options;
    options.jacobianReuseCjChange = change;
    EXPECT_THROW(DaeIntegrator(2, decayResidual, kIds, options), InvalidInputError) << change;
  }
}

}  // namespace
}  // namespace mechsim::core
