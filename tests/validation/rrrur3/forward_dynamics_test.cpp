// Forward dynamics (rrrur3.md §8) against inverse dynamics, statics and energy (V20–V26). Runs use
// rtol = 1e-10 and atol = 1e-12 as rrrur3.md §11 requires.
#include <gtest/gtest.h>

#include <functional>

#include "mechsim/rrrur3/forward_dynamics.hpp"
#include "mechsim/rrrur3/inverse_dynamics.hpp"
#include "mechsim/rrrur3/thesis_trajectory.hpp"
#include "mechsim/test/ggl_jacobian_check.hpp"
#include "rrrur3_test_util.hpp"

namespace mechsim::rrrur3 {
namespace {

struct PathState {
  PlatformMotion motion;
  JointVector q, qd, qdd;
};

PathState pathState(const Model& model, const core::QuinticPoseTrajectory& path, double t) {
  PathState s{platformMotion(path.at(t)), {}, {}, {}};
  s.q = inverseKinematics(model, s.motion.pose);
  s.qd = velocityIk(model, s.q, s.motion.twist());
  s.qdd = accelerationIk(model, s.q, s.qd, s.motion.accelerations());
  return s;
}

// τ as a function of time and state, evaluated inside the residual: the closed loop of V22/V23.
using TorqueLaw = std::function<Vector6d(double t, const JointVector& q, const JointVector& v)>;

class DrivenSystem final : public core::ConstrainedSystem {
 public:
  DrivenSystem(const ClosedLoopSystem& system, TorqueLaw law) : s_(system), law_(std::move(law)) {}
  int positionSize() const override { return 18; }
  int velocitySize() const override { return 18; }
  int constraintSize() const override { return 12; }
  int inputSize() const override { return 6; }
  void positionRate(core::ConstVectorRef q, core::ConstVectorRef v, core::VectorRef r) const override { s_.positionRate(q, v, r); }
  void constraints(core::ConstVectorRef q, core::VectorRef phi) const override { s_.constraints(q, phi); }
  void constraintJacobians(core::ConstVectorRef q, Eigen::MatrixXd& a, Eigen::MatrixXd& b) const override {
    s_.constraintJacobians(q, a, b);
  }
  void motionResidual(double t, core::ConstVectorRef q, core::ConstVectorRef v, core::ConstVectorRef a, core::ConstVectorRef,
                      core::VectorRef r) const override {
    s_.motionResidual(t, q, v, a, law_(t, q, v), r);
  }
  void massMatrix(core::ConstVectorRef q, Eigen::MatrixXd& M) const override { s_.massMatrix(q, M); }
  void jacobianRateTimesVelocity(core::ConstVectorRef q, core::ConstVectorRef v, core::VectorRef r) const override {
    s_.jacobianRateTimesVelocity(q, v, r);
  }
  double energy(core::ConstVectorRef q, core::ConstVectorRef v) const override { return s_.energy(q, v); }

 private:
  const ClosedLoopSystem& s_;
  TorqueLaw law_;
};

// τ_ID(t) along the thesis path, recomputed only when t changes (IDA's difference-quotient
// Jacobian evaluates the residual 60 times at one t).
class PathFeedforward {
 public:
  explicit PathFeedforward(const Model& model) : model_(model), path_(thesisTrajectory()) {}
  const PathState& state(double t) {
    if (t != t_) {
      t_ = t;
      state_ = pathState(model_, path_, t);
      tau_ = inverseDynamics(model_, solver_, state_.q, state_.qd, state_.qdd, thesisExternalLoad()).tau;
    }
    return state_;
  }
  const Vector6d& tau(double t) {
    state(t);
    return tau_;
  }

 private:
  const Model& model_;
  core::QuinticPoseTrajectory path_;
  NewtonEulerSolver solver_;
  double t_ = NAN;
  PathState state_;
  Vector6d tau_;
};

core::DaeOptions tightOptions(const core::GglDae& dae) {
  core::DaeOptions o;
  o.relativeTolerance = 1e-10;
  o.absoluteTolerances = Eigen::VectorXd::Constant(dae.size(), 1e-12);
  // Multipliers are outside the error test; a loose Newton tolerance on them avoids spurious
  // corrector failures at small steps (their corrections carry eps/h² rounding, index 2).
  o.absoluteTolerances.tail(24).setConstant(1.0);
  return o;
}

struct RunResult {
  double maxPhi = 0.0, maxGv = 0.0;
  JointVector q, v;
};

// Integrates from (q0, v0) at t0 to t1 under the law, sampling constraint drift every `every` s.
RunResult integrate(const ClosedLoopSystem& system, const TorqueLaw& law, double t0, double t1, const JointVector& q0,
                    const JointVector& v0, double every = 0.01) {
  const DrivenSystem driven(system, law);
  const core::GglDae dae(driven);
  Eigen::VectorXd y, yp;
  dae.consistentValues(t0, q0, v0, Eigen::VectorXd::Zero(6), y, yp);
  core::DaeIntegrator ida(
      dae.size(), [&](double t, core::ConstVectorRef a, core::ConstVectorRef b, core::VectorRef r) {
        dae.residual(t, a, b, Eigen::VectorXd::Zero(6), r);
      },
      dae.differentialIds(), tightOptions(dae));
  ida.reinitialize(t0, y, yp);
  RunResult result;
  for (double t = t0; t < t1 - 1e-12;) {
    t = std::min(t1, t + every);
    ida.advanceTo(t);
    Eigen::VectorXd phi(12);
    system.constraints(ida.y().head(18), phi);
    Eigen::MatrixXd G, J;
    system.constraintJacobians(ida.y().head(18), G, J);
    result.maxPhi = std::max(result.maxPhi, phi.cwiseAbs().maxCoeff());
    result.maxGv = std::max(result.maxGv, (G * ida.y().segment(18, 18)).cwiseAbs().maxCoeff());
  }
  result.q = ida.y().head(18);
  result.v = ida.y().segment(18, 18);
  return result;
}

void expectNoDrift(const RunResult& r) {  // V24
  EXPECT_LE(r.maxPhi, 1e-9);
  EXPECT_LE(r.maxGv, 1e-8);
}

double rotationError(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST(Rrrur3ForwardDynamics, StructuredJacobianMatchesCentralDifferences) {
  // The plant's Newton matrix (GglDae::jacobian: exact multiplier columns, forward differences for
  // q and v) against central differences of the whole residual, on the moving thesis path with
  // non-zero multipliers and y' off the solution, so that every block is exercised.
  const Model model(Parameters::thesis());
  const PathState s = pathState(model, thesisTrajectory(), 2.5);
  const ClosedLoopSystem system(model);
  const core::GglDae dae(system);
  Eigen::VectorXd y, yp;
  const Vector6d tau = Vector6d::Constant(0.3);
  dae.consistentValues(0.0, s.q, s.qd, tau, y, yp);
  y.tail(kConstraints).setConstant(1e-3);  // μ
  yp.head(18) += JointVector::Constant(0.01);
  const double cj = 2.0 / 1e-3;  // BDF2 at h = 1 ms
  Eigen::MatrixXd J;
  dae.jacobian(0.0, cj, y, yp, tau, J);
  const Eigen::MatrixXd reference = mechsim::test::gglJacobianByCentralDifferences(dae, 0.0, cj, y, yp, tau);
  // Forward differences: √ε-relative truncation of the kinematics' second derivatives times the
  // loads (~10 N·m) and rounding ε |F| / δ; 1e-5 of the largest entry (cj M ~ 1e2) covers both.
  EXPECT_LT((J - reference).cwiseAbs().maxCoeff(), 1e-5 * reference.cwiseAbs().maxCoeff());
  EXPECT_LT((J - reference).rightCols(2 * kConstraints).cwiseAbs().maxCoeff(), 1e-8);  // exact columns
}

TEST(Rrrur3ForwardDynamics, InputForcesAreTheResidualDifference) {
  // The plant's B u (used for the jumps of the held torques) against the residual without and with
  // u, ConstrainedSystem's default: both sides evaluate the same open-chain dynamics, so they differ
  // by the rounding of |ID| ~ 1 N·m only.
  const Model model(Parameters::thesis());
  const PathState s = pathState(model, thesisTrajectory(), 2.5);
  const ClosedLoopSystem system(model);
  const Vector6d u = (Vector6d() << 0.3, -0.2, 0.1, 0.7, -0.5, 0.25).finished();
  Eigen::VectorXd Bu(18), byResidual(18);
  system.inputForces(0.0, s.q, s.qd, u, Bu);
  system.core::ConstrainedSystem::inputForces(0.0, s.q, s.qd, u, byResidual);
  EXPECT_LT((Bu - byResidual).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_EQ(Bu[1], u[0]);   // τ76 of chain 1 drives its second joint
  EXPECT_EQ(Bu[14], u[5]);  // τ98 of chain 3 its third
}

TEST(Rrrur3ForwardDynamics, V20_ConsistentInitialisationAndRest) {
  const Model model(Parameters::thesis());
  const core::QuinticPoseTrajectory path = thesisTrajectory();
  for (double t : {0.0, 1.3, 2.5, 4.1}) {
    const PathState s = pathState(model, path, t);
    Plant plant(model);
    plant.initialize(t, s.q, s.qd, thesisExternalLoad());
    plant.step(1e-3, Vector6d::Zero());
    EXPECT_LE(plant.initialResidual(), 1e-10) << t;
  }
  Parameters p = Parameters::thesis();
  p.gravity = 0.0;
  const Model weightless(p);
  const PathState s = pathState(weightless, path, 2.5);
  Plant plant(weightless);
  plant.initialize(0.0, s.q, JointVector::Zero(), Vector6d::Zero());
  for (int k = 0; k < 10; ++k) plant.step(0.01, Vector6d::Zero());
  // No force acts, so nothing moves but round-off: Φ(q0) is ~1e-17 (IK closure), which the GGL
  // multiplier μ removes by moving q by the same order.
  EXPECT_LE((plant.q() - s.q).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LE(plant.v().cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Rrrur3ForwardDynamics, V21_StaticTorquesHoldThePose) {
  const Model model(Parameters::thesis());
  const core::QuinticPoseTrajectory path = thesisTrajectory();
  const ClosedLoopSystem system = [&] {
    ClosedLoopSystem s(model);
    s.setExternalLoad(thesisExternalLoad());
    return s;
  }();
  NewtonEulerSolver solver;
  for (double t : {0.0, 2.5, 5.0}) {
    const JointVector q0 = inverseKinematics(model, poseFromTask(path.at(t).position));
    const Vector6d tau = statics(model, solver, q0, thesisExternalLoad()).tau;
    const JointVector qdd = forwardAccelerations(model, system, q0, JointVector::Zero(), tau);
    EXPECT_LE(qdd.cwiseAbs().maxCoeff(), 1e-8) << t;
    const RunResult r = integrate(system, [&](double, const JointVector&, const JointVector&) { return tau; }, 0.0, 0.5,
                                  q0, JointVector::Zero());
    EXPECT_LE((r.q - q0).cwiseAbs().maxCoeff(), 1e-8) << t;
    EXPECT_LE((system.platformPose(r.q).P - system.platformPose(q0).P).norm(), 1e-9) << t;
    expectNoDrift(r);
  }
}

TEST(Rrrur3ForwardDynamics, V22_InverseThenForwardReturnsTheIkAccelerations) {
  const Model model(Parameters::thesis());
  const core::QuinticPoseTrajectory path = thesisTrajectory();
  ClosedLoopSystem system(model);
  system.setExternalLoad(thesisExternalLoad());
  NewtonEulerSolver solver;
  for (int k = 0; k <= 60; ++k) {  // ≥ 51 samples
    const double t = k * kThesisDuration / 60;
    const PathState s = pathState(model, path, t);
    const Vector6d tau = inverseDynamics(model, solver, s.q, s.qd, s.qdd, thesisExternalLoad()).tau;
    const JointVector qdd = forwardAccelerations(model, system, s.q, s.qd, tau);
    // Accelerations of O(0.1 rad/s²) through two dense solves: 1e-8 rad/s² (spec).
    EXPECT_LE((qdd - s.qdd).cwiseAbs().maxCoeff(), 1e-8) << t;
  }
}

TEST(Rrrur3ForwardDynamics, V22_WindowedRoundTrip) {
  const Model model(Parameters::thesis());
  const core::QuinticPoseTrajectory path = thesisTrajectory();
  ClosedLoopSystem system(model);
  system.setExternalLoad(thesisExternalLoad());
  PathFeedforward cache(model);
  const TorqueLaw feedforward = [&](double t, const JointVector&, const JointVector&) { return cache.tau(t); };
  for (int w = 0; w < 20; ++w) {
    const double t0 = 0.25 * w, t1 = t0 + 0.25;
    const PathState s = pathState(model, path, t0);
    const RunResult r = integrate(system, feedforward, t0, t1, s.q, s.qd, 0.05);
    const PlatformPose reached = system.platformPose(r.q), wanted = poseFromTask(path.at(t1).position);
    EXPECT_LE((reached.P - wanted.P).norm(), 1e-7) << t0;
    EXPECT_LE(rotationError(reached.R, wanted.R), 1e-6) << t0;
    expectNoDrift(r);
  }
}

TEST(Rrrur3ForwardDynamics, V23_FullPathWithJointFeedback) {
  const Model model(Parameters::thesis());
  const core::QuinticPoseTrajectory path = thesisTrajectory();
  ClosedLoopSystem system(model);
  system.setExternalLoad(thesisExternalLoad());
  PathFeedforward cache(model);
  const double Kp = 20.0, Kd = 0.2;  // N·m/rad, N·m·s/rad (rrrur3.md V23)
  const TorqueLaw law = [&](double t, const JointVector& q, const JointVector& v) {
    Vector6d tau = cache.tau(t);
    const PathState& s = cache.state(t);
    for (int i = 0; i < kChains; ++i)
      for (int k = 0; k < 2; ++k) {
        const int j = 6 * i + 1 + k;
        tau[2 * i + k] += Kp * (s.q[j] - q[j]) + Kd * (s.qd[j] - v[j]);
      }
    return tau;
  };
  const PathState s0 = pathState(model, path, 0.0);
  double worstP = 0.0, worstR = 0.0;
  JointVector q = s0.q, v = s0.qd;
  RunResult total;
  for (int k = 0; k < 10; ++k) {  // check the platform error every 0.5 s
    const RunResult r = integrate(system, law, 0.5 * k, 0.5 * (k + 1), q, v, 0.05);
    q = r.q;
    v = r.v;
    total.maxPhi = std::max(total.maxPhi, r.maxPhi);
    total.maxGv = std::max(total.maxGv, r.maxGv);
    const PlatformPose reached = system.platformPose(q), wanted = poseFromTask(path.at(0.5 * (k + 1)).position);
    worstP = std::max(worstP, (reached.P - wanted.P).norm());
    worstR = std::max(worstR, rotationError(reached.R, wanted.R));
  }
  EXPECT_LE(worstP, 1e-6);
  EXPECT_LE(worstR, 1e-5);
  expectNoDrift(total);
}

TEST(Rrrur3ForwardDynamics, V25_EnergyIsConservedWithoutGravityLoadOrTorque) {
  Parameters p = Parameters::thesis();
  p.gravity = 0.0;
  const Model model(p);
  const ClosedLoopSystem system(model);  // F_e = 0
  const PathState s = pathState(model, thesisTrajectory(), 2.5);
  const double e0 = system.energy(s.q, s.qd);
  const RunResult r = integrate(system, [](double, const JointVector&, const JointVector&) { return Vector6d::Zero(); },
                                0.0, 1.0, s.q, s.qd, 0.1);  // 1 s, longer than V25's 0.2 s
  // With rtol 1e-10 the BDF energy error stays near 1e-8 relative: 1e-6 (spec).
  EXPECT_LE(std::abs(system.energy(r.q, r.v) - e0), 1e-6 * e0);
  EXPECT_GT(e0, 0.0);
  expectNoDrift(r);
}

TEST(Rrrur3ForwardDynamics, V26_PlatformSharesDoNotChangeTheAccelerations) {
  const Model model(Parameters::thesis());
  ClosedLoopSystem shared(model), welded(model, {1.0, 0.0, 0.0});
  shared.setExternalLoad(thesisExternalLoad());
  welded.setExternalLoad(thesisExternalLoad());
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < test::kRandomSamples; ++n) {
    JointVector q;
    const PlatformPose pose = test::randomReachablePose(model, rng, q);
    PlatformMotion m;
    m.pose = pose;
    m.velocity = 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    m.omega = Eigen::Vector3d(u(rng), u(rng), u(rng));
    const JointVector qd = velocityIk(model, q, m.twist());
    const Vector6d tau = (Vector6d() << u(rng), u(rng), u(rng), u(rng), u(rng), u(rng)).finished();
    const JointVector a = forwardAccelerations(model, shared, q, qd, tau);
    const JointVector b = forwardAccelerations(model, welded, q, qd, tau);
    // Same physics, two saddle-point solves: round-off relative to the largest acceleration.
    EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-10 * std::max(1.0, a.cwiseAbs().maxCoeff())) << n;
  }
}

TEST(Rrrur3ForwardDynamics, ErrorsAndPlantStateRestore) {
  const Model model(Parameters::thesis());
  const ClosedLoopSystem system(model);
  const PathState s = pathState(model, thesisTrajectory(), 1.0);
  EXPECT_THROW(forwardAccelerations(model, system, s.q, s.qd, Vector6d::Constant(NAN)), core::InvalidInputError);
  Plant plant(model);
  JointVector off = s.q;
  off[3] += 0.01;  // not assembled
  plant.initialize(0.0, off, s.qd, Vector6d::Zero());
  EXPECT_THROW(plant.step(1e-3, Vector6d::Zero()), core::ModelError);
  // A restored state continues bit-identically (both runs restart IDA at the saved point).
  NewtonEulerSolver solver;
  const Vector6d tau = statics(model, solver, s.q, thesisExternalLoad()).tau;
  plant.initialize(0.0, s.q, s.qd, thesisExternalLoad());
  for (int k = 0; k < 5; ++k) plant.step(1e-3, tau);
  const double t = plant.time();
  const JointVector q = plant.q(), v = plant.v();
  plant.requestRestart();  // as rrrur3.plant does on saveState
  for (int k = 0; k < 5; ++k) plant.step(1e-3, tau);
  const JointVector expected = plant.q();
  plant.restore(t, q, v);
  for (int k = 0; k < 5; ++k) plant.step(1e-3, tau);
  EXPECT_EQ(plant.q(), expected);
  EXPECT_LE(plant.constraintResidual(), 1e-9);
}

}  // namespace
}  // namespace mechsim::rrrur3
