// Forward dynamics of the humanoid (humanoid.md §11, V30–V34): the GGL DAE of HumanoidSystem through the
// core IDA wrapper, with the stance foot welded and the support switched at step boundaries.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mechsim/core/tree_energy.hpp"
#include "mechsim/core/tree_kinematics.hpp"
#include "mechsim/humanoid/forward_dynamics.hpp"
#include "mechsim/humanoid/gait.hpp"
#include "mechsim/humanoid/inverse_dynamics.hpp"
#include "mechsim/humanoid/stance_weld.hpp"
#include "mechsim/test/ggl_jacobian_check.hpp"

namespace mechsim::humanoid {
namespace {

// Gait → IK → physical-mode inverse dynamics at t.
struct Reference {
  explicit Reference(const HumanoidModel& m) : gait(GaitParameters{}), ik(m), id(m) {}
  void at(double t) {
    g = gait.sample(std::min(t, gait.endTime()));
    const IkTarget target = g.ikTarget();
    ik.solve(target, IkLevel::acceleration, q, v, a);
    id.compute(q, v, a, g.stance, r);
  }
  Gait gait;
  LegIk ik;
  HumanoidInverseDynamics id;
  GaitSample g;
  Eigen::VectorXd q, v, a;
  InverseDynamicsResult r;
};

// The support GglDae is built for (it fixes the constraint count).
HumanoidSystem& withStance(HumanoidSystem& s) {
  s.setSupport(Side::left, {});
  return s;
}

core::Vector6d momentum(const HumanoidModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  core::TreeData d(m.tree());
  core::forwardKinematics(m.tree(), d, q, v);
  return core::centroidalMomentum(m.tree(), d);
}

// Flight without contact, integrated tightly enough for the 1e-6 conservation bounds.
ForwardDynamicsOptions freeFlightOptions() {
  ForwardDynamicsOptions o;
  o.contact = ContactMode::none;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  return o;
}

// Pelvis 0.8 m up, knees bent, random base and joint rates (toes locked), reproducible by seed.
void randomFlightState(const HumanoidModel& m, unsigned seed, Eigen::VectorXd& q, Eigen::VectorXd& v) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  q = m.tree().neutralConfiguration();
  v.resize(kNv);
  for (int i = 0; i < kNv; ++i) v[i] = u(rng);
  v[12] = v[19] = 0.0;  // the toes are locked
  q.segment<3>(4) << 0.0, 0.0, 0.8;
  q[7 + 2] = q[7 + 9] = 0.5;  // knees bent
}

TEST(HumanoidForwardDynamics, FreeFlightConservesMomentumAndEnergy) {
  // V30: no gravity, zero torques, no contact: P, L about the CoM and E are constants of the motion.
  HumanoidParameters p = HumanoidParameters::defaults();
  p.gravity = 0.0;
  const HumanoidModel m(p);
  HumanoidForwardDynamics fd(m, freeFlightOptions());
  Eigen::VectorXd q, v;
  randomFlightState(m, 7, q, v);
  fd.initialize(0.0, q, v, Eigen::VectorXd::Zero(kJoints));
  const core::Vector6d h0 = momentum(m, q, v);
  const double E0 = fd.energy();
  double maxNormError = 0.0;
  for (int k = 1; k <= 10; ++k) {
    fd.advanceTo(0.1 * k);
    maxNormError = std::max(maxNormError, std::abs(fd.q().head<4>().norm() - 1.0));
  }
  const core::Vector6d h1 = momentum(m, fd.q(), fd.v());
  // 1e-6 relative (humanoid.md §11.6 item 1) at rtol 1e-10.
  EXPECT_LT((h1.tail<3>() - h0.tail<3>()).norm(), 1e-6 * h0.tail<3>().norm());
  EXPECT_LT((h1.head<3>() - h0.head<3>()).norm(), 1e-6 * h0.head<3>().norm());
  EXPECT_NEAR(fd.energy(), E0, 1e-6 * E0);
  // The norm is kept by the kinematics (q̇ = ½ G ω is tangent to |quat| = 1): drift is IDA's
  // truncation in the normal direction only.
  EXPECT_LT(maxNormError, 1e-8);
  EXPECT_LT(fd.constraintResidual(), 1e-9);  // the toe locks
  std::printf("free flight 1 s: |dP|/|P| = %.2e, |dL|/|L| = %.2e, |dE|/E = %.2e, max ||quat|-1| = %.2e\n",
              (h1.tail<3>() - h0.tail<3>()).norm() / h0.tail<3>().norm(),
              (h1.head<3>() - h0.head<3>()).norm() / h0.head<3>().norm(), std::abs(fd.energy() - E0) / E0, maxNormError);
}

TEST(HumanoidForwardDynamics, FreeFlightWithGravityFallsAsOneBody) {
  // V31 (humanoid.md §11.6 item 2): no contact, zero torques, g = 9.81: E constant, P_z(t) = P_z(0) − M g t,
  // P_x, P_y and L about the CoM constant (gravity acts at the CoM).
  const HumanoidModel m;
  double M = 0.0;
  for (const auto& b : m.parameters().bodies) M += b.mass;
  HumanoidForwardDynamics fd(m, freeFlightOptions());
  Eigen::VectorXd q, v;
  randomFlightState(m, 11, q, v);
  fd.initialize(0.0, q, v, Eigen::VectorXd::Zero(kJoints));
  const core::Vector6d h0 = momentum(m, q, v);
  const double E0 = fd.energy(), g = m.parameters().gravity;
  double worstP = 0.0, worstL = 0.0, worstE = 0.0;
  for (int k = 1; k <= 10; ++k) {
    const double t = 0.1 * k;
    fd.advanceTo(t);
    const core::Vector6d h = momentum(m, fd.q(), fd.v());
    Eigen::Vector3d P0 = h0.tail<3>();
    P0.z() -= M * g * t;
    worstP = std::max(worstP, (h.tail<3>() - P0).norm());
    worstL = std::max(worstL, (h.head<3>() - h0.head<3>()).norm());
    worstE = std::max(worstE, std::abs(fd.energy() - E0));
  }
  // 1e-6 relative (humanoid.md §11.6 item 1, the same integrator settings): P against the momentum the fall
  // builds over 1 s (M g · 1 s = 589 N·s), L and E against their initial values.
  EXPECT_LT(worstP, 1e-6 * M * g);
  EXPECT_LT(worstL, 1e-6 * h0.head<3>().norm());
  EXPECT_LT(worstE, 1e-6 * std::abs(E0));
  std::printf("free fall 1 s: max |P - (P0 - M g t e_z)| = %.2e N.s, |dL|/|L| = %.2e, |dE|/|E| = %.2e\n", worstP,
              worstL / h0.head<3>().norm(), worstE / std::abs(E0));
}

TEST(HumanoidForwardDynamics, InverseDynamicsTorquesReproduceTheGaitAccelerations) {
  // Inverse ↔ forward at gait states: the welded KKT accelerations under the physical-mode torques
  // are the IK ν̇, and the weld force is the physical-mode ground wrench.
  const HumanoidModel m;
  Reference ref(m);
  HumanoidSystem sys(m);
  core::GglDae dae(withStance(sys));
  for (double t : {0.05, 0.2, 0.45, 0.55, 0.8}) {
    ref.at(t);
    const Side st = ref.g.stance[0] ? Side::left : Side::right;
    core::TreeData d(m.tree());
    core::forwardKinematics(m.tree(), d, ref.q);
    sys.setSupport(st, StanceWeld(m).pose(d, st));
    Eigen::VectorXd vdot, lambda;
    dae.accelerations(t, ref.q, ref.v, ref.r.tau, vdot, lambda);
    // 1e-8 relative: a 36 x 36 KKT solve of a well-conditioned system.
    EXPECT_LT((vdot - ref.a).cwiseAbs().maxCoeff(), 1e-8 * ref.a.cwiseAbs().maxCoeff()) << t;
    const core::Vector6d w = sys.groundWrench(ref.q, lambda);
    const ContactWrench& cw = ref.r.foot[static_cast<int>(st)];
    EXPECT_LT((w.head<3>() - cw.moment).norm(), 1e-8 * cw.force.norm()) << t;
    EXPECT_LT((w.tail<3>() - cw.force).norm(), 1e-8 * cw.force.norm()) << t;
  }
}

TEST(HumanoidForwardDynamics, StructuredJacobianMatchesCentralDifferences) {
  // The plant's Newton matrix (GglDae::jacobian: exact multiplier columns, forward differences for
  // q and ν) against central differences of the whole residual, mid-step on the gait with the left
  // foot welded where it is, non-zero multipliers and y' off the solution.
  const HumanoidModel m;
  Reference ref(m);
  ref.at(0.23);
  HumanoidSystem system(m);
  core::TreeData d(m.tree());
  core::forwardKinematics(m.tree(), d, ref.q);
  system.setSupport(Side::left, StanceWeld(m).pose(d, Side::left));
  const core::GglDae dae(system);
  Eigen::VectorXd y, yp;
  dae.consistentValues(0.0, ref.q, ref.v, ref.r.tau, y, yp);
  const int nc = system.constraintSize();
  y.tail(nc).setConstant(1e-3);  // μ
  yp.head(kNq) += Eigen::VectorXd::Constant(kNq, 0.01);
  const double cj = 2.0 / 1e-3;  // BDF2 at h = 1 ms
  Eigen::MatrixXd J;
  dae.jacobian(0.0, cj, y, yp, ref.r.tau, J);
  const Eigen::MatrixXd reference = test::gglJacobianByCentralDifferences(dae, 0.0, cj, y, yp, ref.r.tau);
  // Forward differences: √ε-relative truncation of second derivatives of the tree's dynamics and
  // rounding ε |F| / δ (|F| up to ~1e3 N·m); 1e-5 of the largest entry (cj M) covers both.
  EXPECT_LT((J - reference).cwiseAbs().maxCoeff(), 1e-5 * reference.cwiseAbs().maxCoeff());
  EXPECT_LT((J - reference).rightCols(2 * nc).cwiseAbs().maxCoeff(), 1e-7);  // the exact (linear) columns
  EXPECT_EQ(dae.jacobianResidualEvaluations(), kNq + kNv + 1);
}

TEST(HumanoidForwardDynamics, InputForcesAreTheResidualDifference) {
  // B u = [0_6; u] against the residual without and with u (ConstrainedSystem's default), mid-step:
  // both evaluate the same RNEA, so they differ by the rounding of |h| ~ 1e3 N·m.
  const HumanoidModel m;
  Reference ref(m);
  ref.at(0.23);
  const HumanoidSystem system(m);
  Eigen::VectorXd Bu(kNv), byResidual(kNv);
  system.inputForces(0.0, ref.q, ref.v, ref.r.tau, Bu);
  system.core::ConstrainedSystem::inputForces(0.0, ref.q, ref.v, ref.r.tau, byResidual);
  EXPECT_LT((Bu - byResidual).cwiseAbs().maxCoeff(), 1e-11);
  EXPECT_EQ(Bu.head<6>().cwiseAbs().maxCoeff(), 0.0);  // the floating base is not actuated
}

TEST(HumanoidForwardDynamics, SingleSupportHoldStaysAtRest) {
  // V32: the t = 0 R1 pose at rest on the left foot, with the physical-mode torques for ν̇ = 0.
  const HumanoidModel m;
  Reference ref(m);
  ref.at(0.0);
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(kNv);
  const bool left[2] = {true, false};
  InverseDynamicsResult r;
  HumanoidInverseDynamics(m).compute(ref.q, v0, v0, left, r);
  ForwardDynamicsOptions o;
  o.stepTime = 10.0;  // no support exchange within the run
  HumanoidForwardDynamics fd(m, o);
  fd.initialize(0.0, ref.q, v0, r.tau);
  double drift = 0.0;
  for (int k = 1; k <= 4; ++k) {
    fd.advanceTo(0.25 * k);
    drift = std::max({drift, (fd.q() - ref.q).cwiseAbs().maxCoeff(), fd.v().cwiseAbs().maxCoeff()});
    EXPECT_LT(fd.constraintResidual(), 1e-8);  // V34: |Φ| and |J ν| (humanoid.md §11.6 item 4: 1e-8)
  }
  // 1e-6 over 1 s (humanoid.md V32): the equilibrium is unstable (IPM), so this bounds IDA's error growth.
  EXPECT_LT(drift, 1e-6);
  std::printf("single-support hold 1 s: max |q - q0|, |v| = %.2e\n", drift);
}

TEST(HumanoidForwardDynamics, InverseToForwardRoundTripAlongTheGaitWithSwitching) {
  // V33 + V34: torques from physical-mode inverse dynamics evaluated inside the residual at every t,
  // integrated over both steps with the support exchange at 0.5 s.
  const HumanoidModel m;
  Reference ref(m), inside(m);
  ForwardDynamicsOptions o;
  // humanoid.md §11.6 item 3 first planned rtol 1e-9; at that setting this open-loop run ends 4.6e-4 rad off
  // (the error grows ~e^{10 t}: stance knee, then the light swing foot's ankle roll) and scales with the
  // tolerance, so the 1e-5 bound needs 1e-11.
  o.rtol = 1e-11;
  o.atol = 1e-13;
  HumanoidForwardDynamics fd(m, o);
  ref.at(0.0);
  fd.initialize(0.0, ref.q, ref.v, ref.r.tau);
  fd.setInputFunction([&](double t, Eigen::VectorXd& u) {
    inside.at(t);
    u = inside.r.tau;
  });
  double worstAngle = 0.0, worstPelvis = 0.0, worstResidual = 0.0, worstNorm = 0.0;
  for (int k = 1; k <= 20; ++k) {
    const double t = 0.05 * k;
    fd.advanceTo(t);
    ref.at(t);
    worstAngle = std::max(worstAngle, (fd.q().tail<kJoints>() - ref.q.tail<kJoints>()).cwiseAbs().maxCoeff());
    worstPelvis = std::max(worstPelvis, (fd.q().segment<3>(4) - ref.q.segment<3>(4)).cwiseAbs().maxCoeff());
    worstResidual = std::max(worstResidual, fd.constraintResidual());
    worstNorm = std::max(worstNorm, std::abs(fd.q().head<4>().norm() - 1.0));
  }
  ASSERT_EQ(fd.impacts().size(), 2u);  // at 0.5 s and at 1.0 s
  // humanoid.md §11.6 item 3: 1e-5 over the run (open-loop unstable, e^{w·1 s} ≈ 38), impact ≤ 1e-6 m/s.
  EXPECT_LT(worstAngle, 1e-5);
  EXPECT_LT(worstPelvis, 1e-5);
  EXPECT_LT(fd.impacts()[0].impactVelocity, 1e-6);
  EXPECT_EQ(fd.impacts()[0].stance, Side::right);
  EXPECT_LT(worstResidual, 1e-8);  // V34
  EXPECT_LT(worstNorm, 1e-8);      // kept by the kinematics (no norm constraint, see humanoid_system.hpp)
  std::printf("round trip 0-1 s: max |theta - ref| = %.2e rad, |c - ref| = %.2e m, impact %.2e m/s, "
              "max residual %.2e, max ||quat|-1| %.2e\n",
              worstAngle, worstPelvis, fd.impacts()[0].impactVelocity, worstResidual, worstNorm);
}

}  // namespace
}  // namespace mechsim::humanoid
