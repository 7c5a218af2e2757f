// DaeIntegrator::continueAcrossJump with GglDae::inputJump: IDA integrating across the steps of a
// held input (zero-order hold, 1 ms), against the closed-form hold solution of a point mass on a
// line and against restarting IDA at every step on a pendulum; the jump terms against differences
// of the saddle-point accelerations; the argument checks.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "mechsim/core/dae_integrator.hpp"
#include "mechsim/core/ggl_dae.hpp"

namespace mechsim::core {
namespace {

constexpr double kHold = 1e-3;  // s, the communication step

// A point mass m in the plane on the line y = 0 under a held force u = (ux, uy) and gravity −g ŷ.
// Φ = y, J = (0, 1); F_v = m v̇ + (0, m g) − u − Jᵀ λ, so ẍ = ux / m and λ = m g − uy. Under a
// piecewise-constant u the motion is a parabola per hold: x_{k+1} = x_k + h v_k + h² ux / (2 m).
class MassOnLine : public ConstrainedSystem {
 public:
  int positionSize() const override { return 2; }
  int velocitySize() const override { return 2; }
  int constraintSize() const override { return 1; }
  int inputSize() const override { return 2; }
  void positionRate(ConstVectorRef, ConstVectorRef v, VectorRef qdot) const override { qdot = v; }
  void constraints(ConstVectorRef q, VectorRef phi) const override { phi[0] = q[1]; }
  void constraintJacobians(ConstVectorRef, Eigen::MatrixXd& phiQ, Eigen::MatrixXd& J) const override {
    phiQ = Eigen::RowVector2d(0.0, 1.0);
    J = phiQ;
  }
  void motionResidual(double, ConstVectorRef, ConstVectorRef, ConstVectorRef vdot, ConstVectorRef u,
                      VectorRef r) const override {
    r = kMass * vdot - u;
    r[1] += kMass * kGravity;
  }
  double energy(ConstVectorRef q, ConstVectorRef v) const override {
    return 0.5 * kMass * v.squaredNorm() + kMass * kGravity * q[1];
  }
  static constexpr double kMass = 2.5, kGravity = 9.81;
};

// A pendulum on a rod of length L in Cartesian coordinates with a held horizontal force u on the bob.
class ForcedPendulum : public ConstrainedSystem {
 public:
  int positionSize() const override { return 2; }
  int velocitySize() const override { return 2; }
  int constraintSize() const override { return 1; }
  int inputSize() const override { return 1; }
  void positionRate(ConstVectorRef, ConstVectorRef v, VectorRef qdot) const override { qdot = v; }
  void constraints(ConstVectorRef q, VectorRef phi) const override { phi[0] = 0.5 * (q.squaredNorm() - kL * kL); }
  void constraintJacobians(ConstVectorRef q, Eigen::MatrixXd& phiQ, Eigen::MatrixXd& J) const override {
    phiQ = q.transpose();
    J = phiQ;
  }
  void motionResidual(double, ConstVectorRef, ConstVectorRef, ConstVectorRef vdot, ConstVectorRef u,
                      VectorRef r) const override {
    r = kMass * vdot;
    r[0] -= u[0];
    r[1] += kMass * 9.81;
  }
  double energy(ConstVectorRef q, ConstVectorRef v) const override {
    return 0.5 * kMass * v.squaredNorm() + kMass * 9.81 * q[1];
  }
  static constexpr double kMass = 1.3, kL = 0.8;
};

// The held input of hold k: steps of varying size and sign in every component.
Eigen::VectorXd heldInput(int k, int size) {
  Eigen::VectorXd u(size);
  for (int i = 0; i < size; ++i) u[i] = 3.0 * std::sin(0.37 * k + 1.1 * i) + (i == 1 ? 20.0 : 0.0);
  return u;
}

enum class AtEachHold { continueAcrossJump, continuePlainly, restart };

struct HoldRun {
  std::vector<Eigen::VectorXd> y;  // at every hold boundary
  DaeStatistics statistics;
};

// Integrates `holds` holds of heldInput from (q0, v0), handling each input step as asked.
HoldRun runHolds(const ConstrainedSystem& system, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0, int holds,
                 AtEachHold policy, double rtol) {
  GglDae dae(system);
  Eigen::VectorXd u = heldInput(0, system.inputSize());
  DaeOptions options;
  options.relativeTolerance = rtol;
  options.absoluteTolerances = dae.absoluteTolerances(rtol * 1e-2, 1.0);
  options.initialStepSize = 1e-5;
  options.jacobianReuseCjChange = 0.9;
  DaeIntegrator ida(
      dae.size(), [&](double t, ConstVectorRef y, ConstVectorRef yp, VectorRef r) { dae.residual(t, y, yp, u, r); },
      dae.differentialIds(), options,
      [&](double t, double cj, ConstVectorRef y, ConstVectorRef yp, Eigen::MatrixXd& J) {
        dae.jacobian(t, cj, y, yp, u, J);
      });
  Eigen::VectorXd y, yp;
  dae.consistentValues(0.0, q0, v0, u, y, yp);
  ida.reinitialize(0.0, y, yp);
  HoldRun run;
  run.y.push_back(ida.y());
  for (int k = 1; k <= holds; ++k) {
    ida.advanceTo(k * kHold);
    run.y.push_back(ida.y());
    const Eigen::VectorXd next = heldInput(k, system.inputSize());
    if (policy == AtEachHold::continueAcrossJump) dae.continueAcrossInputJump(ida, u, next);
    u = next;
    if (policy == AtEachHold::restart) {
      const Eigen::VectorXd q = ida.y().head(system.positionSize());
      const Eigen::VectorXd v = ida.y().segment(system.positionSize(), system.velocitySize());
      dae.consistentValues(ida.time(), q, v, u, y, yp);
      ida.reinitialize(ida.time(), y, yp);
    }
  }
  run.statistics = ida.statistics();
  return run;
}

// The closed-form hold solution of MassOnLine at every hold boundary: (x, y, vx, vy, λ).
std::vector<Eigen::VectorXd> massOnLineExact(double x0, double v0, int holds) {
  std::vector<Eigen::VectorXd> exact;
  double x = x0, v = v0;
  for (int k = 0; k <= holds; ++k) {
    // λ at the end of hold k − 1 answers the input held over it (runHolds records before the step).
    Eigen::VectorXd s(5);
    s << x, 0.0, v, 0.0, MassOnLine::kMass * MassOnLine::kGravity - heldInput(std::max(k - 1, 0), 2)[1];
    exact.push_back(s);
    const double a = heldInput(k, 2)[0] / MassOnLine::kMass;
    x += kHold * v + 0.5 * kHold * kHold * a;
    v += kHold * a;
  }
  return exact;
}

double worstDifference(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b, int head) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, (a[k].head(head) - b[k].head(head)).cwiseAbs().maxCoeff());
  return worst;
}

// With every kink removed, IDA integrates one parabola (ỹ), which BDF of order ≥ 2 reproduces:
// the hold solution to round-off over the first holds, then to the leak of the index-2 multiplier
// noise (λ is outside the error test, with a Newton tolerance of 1 N) into x through the
// difference-quotient Jacobian: 2.5e-11 m after 300 holds at rtol 1e-8 (1e-9 allowed). Going on
// plainly across the same kinks at the same tolerance errs 7e-8 m in ten times the steps.
TEST(JumpContinuation, ReproducesTheClosedFormHoldSolutionOfAMassOnALine) {
  const MassOnLine system;
  const Eigen::Vector2d q0(0.2, 0.0), v0(-0.5, 0.0);
  const HoldRun first = runHolds(system, q0, v0, 10, AtEachHold::continueAcrossJump, 1e-4);
  EXPECT_LT(worstDifference(first.y, massOnLineExact(0.2, -0.5, 10), 4), 1e-15);
  const int holds = 300;
  const std::vector<Eigen::VectorXd> exact = massOnLineExact(0.2, -0.5, holds);
  const HoldRun jump = runHolds(system, q0, v0, holds, AtEachHold::continueAcrossJump, 1e-8);
  const HoldRun plain = runHolds(system, q0, v0, holds, AtEachHold::continuePlainly, 1e-8);
  const double jumpError = worstDifference(jump.y, exact, 4), plainError = worstDifference(plain.y, exact, 4);
  EXPECT_LT(jumpError, 1e-9);
  EXPECT_GT(plainError, 100.0 * jumpError);
  // λ (algebraic) within its Newton tolerance of the held input's m g − u_y.
  for (std::size_t k = 0; k < exact.size(); ++k) EXPECT_NEAR(jump.y[k][4], exact[k][4], 1e-3) << k;
  EXPECT_EQ(jump.statistics.jumpsContinued, holds);
  EXPECT_EQ(jump.statistics.reinitializations, 1);
  EXPECT_LT(jump.statistics.steps, plain.statistics.steps / 2);
  std::printf("mass on a line, %d holds, rtol 1e-8: across jumps error %.1e m (%ld steps), plainly %.1e m (%ld steps)\n",
              holds, jumpError, jump.statistics.steps, plainError, plain.statistics.steps);
}

// Nonlinear: the pendulum under horizontal force steps. The reference restarts IDA from consistent
// values at every step (the exact hold semantics) at rtol 1e-11. Continuing across the jumps at
// rtol 1e-8 agrees to 1.5e-6 (5e-6 allowed: the global error of 1 s of integration at that
// tolerance), in a third of the steps of the plain continuation, which errs 1.2e-5.
TEST(JumpContinuation, AgreesWithRestartingAtEveryStepOnAPendulum) {
  const ForcedPendulum system;
  const int holds = 1000;
  const Eigen::Vector2d q0(ForcedPendulum::kL * std::sin(1.0), -ForcedPendulum::kL * std::cos(1.0)), v0(0.0, 0.0);
  const HoldRun reference = runHolds(system, q0, v0, holds, AtEachHold::restart, 1e-11);
  const HoldRun jump = runHolds(system, q0, v0, holds, AtEachHold::continueAcrossJump, 1e-8);
  const HoldRun plain = runHolds(system, q0, v0, holds, AtEachHold::continuePlainly, 1e-8);
  const double jumpError = worstDifference(jump.y, reference.y, 4), plainError = worstDifference(plain.y, reference.y, 4);
  EXPECT_LT(jumpError, 5e-6);
  EXPECT_LT(2.0 * jumpError, plainError);
  EXPECT_LT(2 * jump.statistics.steps, plain.statistics.steps);
  std::printf("pendulum, %d holds, rtol 1e-8: across jumps error %.1e (%ld steps), plainly %.1e (%ld steps)\n", holds,
              jumpError, jump.statistics.steps, plainError, plain.statistics.steps);
}

// The jump terms are differences of the saddle-point solution under the two inputs.
TEST(JumpContinuation, InputJumpIsTheDifferenceOfTheAccelerations) {
  const ForcedPendulum system;
  const GglDae dae(system);
  const Eigen::Vector2d q(0.5, -0.6245), v(0.3, 0.24);  // J v = 0.15 − 0.1499 ≈ 0: any state will do
  const Eigen::VectorXd u0 = Eigen::VectorXd::Constant(1, 1.5), u1 = Eigen::VectorXd::Constant(1, -4.0);
  Eigen::VectorXd a0, l0, a1, l1, valueJump, rateJump, curvatureJump;
  dae.accelerations(0.0, q, v, u0, a0, l0);
  dae.accelerations(0.0, q, v, u1, a1, l1);
  dae.inputJump(0.0, q, v, u0, u1, valueJump, rateJump, curvatureJump);
  ASSERT_EQ(valueJump.size(), dae.size());
  EXPECT_LT((rateJump.segment(2, 2) - (a1 - a0)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(valueJump[4], l1[0] - l0[0], 1e-12);
  EXPECT_LT((curvatureJump.head(2) - (a1 - a0)).cwiseAbs().maxCoeff(), 1e-12);  // G = 1
  // Only what jumps is non-zero: q and v are continuous, q̇ = v too, μ stays 0.
  EXPECT_EQ(valueJump.head(4).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(rateJump.head(2).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(valueJump[5] + rateJump[4] + rateJump[5], 0.0);
}

TEST(JumpContinuation, RefusesWrongSizesDifferentialValueJumpsAndAStepAhead) {
  const auto residual = [](double, ConstVectorRef y, ConstVectorRef yp, VectorRef r) {
    r[0] = yp[0] + y[0];
    r[1] = y[1] - 2.0 * y[0];
  };
  DaeIntegrator ida(2, residual, Eigen::Vector2d(1.0, 0.0));
  ida.reinitialize(0.0, Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(-1.0, 0.0));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(ida.continueAcrossJump(Eigen::VectorXd::Zero(3), zero, zero), InvalidInputError);
  EXPECT_THROW(ida.continueAcrossJump(zero, zero, Eigen::Vector2d(NAN, 0.0)), InvalidInputError);
  try {
    ida.continueAcrossJump(Eigen::Vector2d(0.1, 0.0), zero, zero);
    FAIL() << "a jump of the differential component was accepted";
  } catch (const InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("differential"), std::string::npos) << e.what();
  }
  const ForcedPendulum pendulum;
  EXPECT_THROW(GglDae(pendulum).continueAcrossInputJump(ida, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1)),
               InvalidInputError);  // a 2-component integrator is not the pendulum's 6-component DAE
  ida.advanceTo(0.1, 1.0);  // IDA may now stand beyond t = 0.1
  Eigen::Vector2d algebraic(0.0, 0.5);
  try {
    ida.continueAcrossJump(algebraic, zero, zero);
    SUCCEED();  // IDA happened to stop exactly at 0.1
  } catch (const InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("horizon"), std::string::npos) << e.what();
  }
}

// An offset too large for y = ỹ + o to keep its digits makes IDA restart from y instead. A rate
// jump of the algebraic y1 (whose equation stays y1 = 2 y0) grows o1 while y1 itself stays ~2.
TEST(JumpContinuation, AnOffsetBeyondRoundingRestartsIda) {
  const auto residual = [](double, ConstVectorRef y, ConstVectorRef yp, VectorRef r) {
    r[0] = yp[0] + y[0];
    r[1] = y[1] - 2.0 * y[0];
  };
  DaeOptions options;
  options.relativeTolerance = 1e-8;
  options.absoluteTolerance = 1e-10;
  DaeIntegrator ida(2, residual, Eigen::Vector2d(1.0, 0.0), options);
  ida.reinitialize(0.0, Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(-1.0, -2.0));
  ida.advanceTo(0.1);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  ida.continueAcrossJump(zero, Eigen::Vector2d(0.0, 1e7), zero);
  ida.advanceTo(0.2);  // o1 = 1e6: rounding 2e-10 > 1e-3 (1e-8 · 1.6 + 1e-10)
  EXPECT_EQ(ida.statistics().reinitializations, 1);
  ida.continueAcrossJump(zero, zero, zero);
  EXPECT_EQ(ida.statistics().reinitializations, 2);
  EXPECT_EQ(ida.statistics().jumpsContinued, 2);
  EXPECT_NEAR(ida.y()[0], std::exp(-0.2), 1e-7);
  EXPECT_NEAR(ida.y()[1], 2.0 * std::exp(-0.2), 1e-7);
  ida.advanceTo(0.3);
  EXPECT_NEAR(ida.y()[1], 2.0 * std::exp(-0.3), 1e-7);
}

}  // namespace
}  // namespace mechsim::core
