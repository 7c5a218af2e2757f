// Statics and inverse dynamics: the 78×78 Newton–Euler system, the reduced 18×18 and the
// multiplier form against each other and against equilibrium, virtual power and linearity (rrrur3.md §6,
// rrrur3.md §7; tests V12 (torques), V13–V19).
#include <gtest/gtest.h>

#include "mechsim/rrrur3/closed_loop.hpp"
#include "mechsim/rrrur3/errors.hpp"
#include "mechsim/rrrur3/inverse_dynamics.hpp"
#include "mechsim/rrrur3/reduced_statics.hpp"
#include "rrrur3_test_util.hpp"

namespace mechsim::rrrur3 {
namespace {

constexpr double kTorqueTolerance = 1e-10;  // N·m, rrrur3.md V13/V18: well above LU round-off (~1e-13 here)

struct RandomState {
  PlatformPose pose;
  JointVector q, qd, qdd;
  PlatformMotion motion;
};

RandomState randomState(const Model& model, std::mt19937& rng, bool moving) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RandomState s;
  s.pose = test::randomReachablePose(model, rng, s.q);
  s.motion.pose = s.pose;
  s.qd.setZero();
  s.qdd.setZero();
  if (moving) {
    s.motion.velocity = 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    s.motion.omega = Eigen::Vector3d(u(rng), u(rng), u(rng));
    s.motion.acceleration = Eigen::Vector3d(u(rng), u(rng), u(rng));
    s.motion.alpha = 5.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    s.qd = velocityIk(model, s.q, s.motion.twist());
    s.qdd = accelerationIk(model, s.q, s.qd, s.motion.accelerations());
  }
  return s;
}

void expectAllFormsAgree(const Model& model, const RandomState& s, const Vector6d& fe) {
  NewtonEulerSolver solver;
  const NewtonEulerSolution& full = inverseDynamics(model, solver, s.q, s.qd, s.qdd, fe);
  const MechanismLoads loads = computeLoads(model, s.q, s.qd, s.qdd, fe);
  const ReducedSolution reduced = solveReduced(loads);
  const MultiplierSolution multiplier = solveMultiplierForm(model, OpenChainDynamics(model), s.q, s.qd, s.qdd, fe);
  // Random poses include ones close to type-II singularities where torques reach 1e3 N·m and
  // every formulation amplifies round-off alike, so the 1e-10 N·m bound scales with the largest
  // value (it is absolute wherever torques are below 1 N·m, as on the thesis path).
  const double scale = std::max(1.0, full.x.cwiseAbs().maxCoeff());
  EXPECT_LT((full.tau - reduced.tau).cwiseAbs().maxCoeff(), kTorqueTolerance * scale) << full.tau.transpose();
  EXPECT_LT((full.tau - multiplier.tau).cwiseAbs().maxCoeff(), kTorqueTolerance * scale) << full.tau.transpose();
  for (int i = 0; i < kChains; ++i)
    EXPECT_LT((full.F45(i) - reduced.F45(loads.frames[i], i)).cwiseAbs().maxCoeff(), kTorqueTolerance * scale);
}

TEST(Rrrur3Statics, ASecondSolveAtTheSameConfigurationReusesTheLuBitForBit) {
  const Model model(Parameters::thesis());
  std::mt19937 rng(5);
  const RandomState s = randomState(model, rng, true);
  const JointVector otherQdd = 2.0 * s.qdd + JointVector::Constant(0.1);
  NewtonEulerSolver reusing, fresh;
  const Vector6d first = inverseDynamics(model, reusing, s.q, s.qd, s.qdd, thesisExternalLoad()).tau;
  const Vector6d second = inverseDynamics(model, reusing, s.q, s.qd, otherQdd, thesisExternalLoad()).tau;
  EXPECT_EQ(reusing.factorizations(), 1);  // only the right-hand side changed
  EXPECT_EQ(second, inverseDynamics(model, fresh, s.q, s.qd, otherQdd, thesisExternalLoad()).tau);
  EXPECT_NE(first, second);
  // A new configuration, or the same one under other geometry, factors again.
  const RandomState t = randomState(model, rng, true);
  inverseDynamics(model, reusing, t.q, t.qd, t.qdd, thesisExternalLoad());
  EXPECT_EQ(reusing.factorizations(), 2);
  const Model other(Parameters::named("default"));
  const NewtonEulerSolution& a = inverseDynamics(other, reusing, t.q, t.qd, t.qdd, thesisExternalLoad());
  NewtonEulerSolver freshOther;
  EXPECT_EQ(a.tau, inverseDynamics(other, freshOther, t.q, t.qd, t.qdd, thesisExternalLoad()).tau);
}

TEST(Rrrur3Statics, V13_ThreeFormulationsAgreeAtRest) {
  const Model model(Parameters::thesis());
  std::mt19937 rng(21);
  for (int n = 0; n < test::kRandomSamples; ++n) expectAllFormsAgree(model, randomState(model, rng, false), thesisExternalLoad());
}

TEST(Rrrur3Statics, V18_ThreeFormulationsAgreeWithRates) {
  const Model model(Parameters::thesis());
  std::mt19937 rng(22);
  for (int n = 0; n < test::kRandomSamples; ++n) expectAllFormsAgree(model, randomState(model, rng, true), thesisExternalLoad());
}

TEST(Rrrur3Statics, V18_InverseDynamicsAtRestIsBitIdenticalToStatics) {
  const Model model(Parameters::thesis());
  std::mt19937 rng(23);
  for (int n = 0; n < test::kRandomSamples; ++n) {
    const RandomState s = randomState(model, rng, false);
    NewtonEulerSolver a, b;
    const NewtonEulerVector st = statics(model, a, s.q, thesisExternalLoad()).x;
    EXPECT_EQ(st, inverseDynamics(model, b, s.q, JointVector::Zero(), JointVector::Zero(), thesisExternalLoad()).x);
  }
}

TEST(Rrrur3Statics, V14_PrintedZ57ChangesOnlyM01xAndM01y) {
  Parameters printed = Parameters::thesis();
  printed.thesisZ57 = true;
  const Model model(Parameters::thesis()), modelZ57(printed);
  std::mt19937 rng(24);
  int changed = 0;
  for (int n = 0; n < test::kRandomSamples; ++n) {
    const RandomState s = randomState(model, rng, false);
    NewtonEulerSolver a, b;
    const NewtonEulerVector x = statics(model, a, s.q, thesisExternalLoad()).x;
    const NewtonEulerVector y = statics(modelZ57, b, s.q, thesisExternalLoad()).x;
    for (int k = 0; k < kNewtonEulerSize; ++k) {
      const bool m01xy = k >= ne::F01(0) && k < ne::F12(0) && (k - ne::F01(0)) % 5 >= 3;
      if (m01xy) {
        changed += std::abs(x[k] - y[k]) > 1e-6;
      } else {
        EXPECT_NEAR(x[k], y[k], kTorqueTolerance) << NewtonEulerSolution::reactionNames()[std::max(0, k - 6)];
      }
    }
  }
  EXPECT_GT(changed, 0);  // the option does act on M01x/M01y
}

TEST(Rrrur3Statics, V15_GlobalEquilibrium) {
  const Model model(Parameters::thesis());
  std::mt19937 rng(25);
  for (int n = 0; n < test::kRandomSamples; ++n) {
    const RandomState s = randomState(model, rng, false);
    NewtonEulerSolver solver;
    const NewtonEulerSolution& x = statics(model, solver, s.q, thesisExternalLoad());
    const MechanismLoads loads = computeLoads(model, s.q, s.qd, s.qdd, thesisExternalLoad());
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();  // about O0
    const auto addForce = [&](const Eigen::Vector3d& f, const Eigen::Vector3d& at) {
      force += f;
      moment += at.cross(f);
    };
    for (int i = 0; i < kChains; ++i) {
      const ChainFrames& f = loads.frames[i];
      const Vector6d F01 = x.F01(i);  // frame 5, about O4
      addForce(f.R5 * F01.head<3>(), f.O4);
      moment += f.R5 * F01.tail<3>();
      for (int b = 0; b < kLinks; ++b)
        addForce(model.chain[i].links[b].mass * model.gravity, loads.links[i][b].cog);
    }
    addForce(model.platform.mass * model.gravity, loads.platform.cog);
    addForce(loads.externalAtP.force, s.pose.P);
    moment += loads.externalAtP.moment;
    // Loads of O(1) N and N·m at 0.2 m: round-off ~1e-14; 1e-10 per rrrur3.md V15.
    EXPECT_LT(force.cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT(moment.cwiseAbs().maxCoeff(), 1e-10);
  }
}

TEST(Rrrur3Statics, V16_VirtualPowerVanishes) {
  const Model model(Parameters::thesis());
  std::mt19937 rng(26);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < test::kRandomSamples; ++n) {
    const RandomState s = randomState(model, rng, false);
    NewtonEulerSolver solver;
    const Vector6d tau = statics(model, solver, s.q, thesisExternalLoad()).tau;
    PlatformMotion virtualMotion;
    virtualMotion.pose = s.pose;
    virtualMotion.velocity = Eigen::Vector3d(u(rng), u(rng), u(rng));
    virtualMotion.omega = Eigen::Vector3d(u(rng), u(rng), u(rng));
    const JointVector qd = velocityIk(model, s.q, virtualMotion.twist());
    double power = 0.0, scale = 0.0;
    for (int i = 0; i < kChains; ++i) {
      const ChainFrames f = chainFrames(model.chain[i], s.q.segment<6>(6 * i));
      const ChainMotion m = chainMotion(f, qd.segment<6>(6 * i), Vector6d::Zero());
      power += tau[2 * i] * qd[6 * i + 1] + tau[2 * i + 1] * qd[6 * i + 2];
      for (int b = 0; b < kLinks; ++b) {
        const core::RigidBodyInertia& body = model.chain[i].links[b];
        const int j = kLinkJoint[b];
        const double p = body.mass * model.gravity.dot(m.velocity(f, j, f.point[j] + f.linkRotation(b) * body.centerOfMass));
        power += p;
        scale += std::abs(p);
      }
    }
    const core::Wrench fe = externalLoadWorld(model, s.pose.R, thesisExternalLoad());
    const Eigen::Vector3d g5 = s.pose.P + s.pose.R * model.platform.centerOfMass;
    const double platformPower = model.platform.mass * model.gravity.dot(virtualMotion.velocity + virtualMotion.omega.cross(g5 - s.pose.P)) +
                                 fe.force.dot(virtualMotion.velocity) + fe.moment.dot(virtualMotion.omega);
    power += platformPower;
    scale += std::abs(platformPower);
    // Sum of O(1) W terms; LU and IK round-off ~1e-13 relative.
    EXPECT_LT(std::abs(power), 1e-10 * std::max(1.0, scale)) << n;
  }
}

TEST(Rrrur3Statics, V17_TorquesAreLinearInGravityAndLoad) {
  Parameters noGravity = Parameters::thesis();
  noGravity.gravity = 0.0;
  const Model model(Parameters::thesis()), weightless(noGravity);
  std::mt19937 rng(27);
  for (int n = 0; n < test::kRandomSamples; ++n) {
    const RandomState s = randomState(model, rng, false);
    NewtonEulerSolver solver;
    const Vector6d both = statics(model, solver, s.q, thesisExternalLoad()).tau;
    const Vector6d gravityOnly = statics(model, solver, s.q, Vector6d::Zero()).tau;
    const Vector6d loadOnly = statics(weightless, solver, s.q, thesisExternalLoad()).tau;
    EXPECT_LT((both - gravityOnly - loadOnly).cwiseAbs().maxCoeff(), kTorqueTolerance);
  }
}

TEST(Rrrur3Statics, V19_ThesisSignAccessors) {
  const Model model(Parameters::thesis());
  std::mt19937 rng(28);
  const RandomState s = randomState(model, rng, false);
  NewtonEulerSolver solver;
  const NewtonEulerSolution& x = statics(model, solver, s.q, thesisExternalLoad());
  for (int i = 0; i < kChains; ++i) {
    EXPECT_EQ(x.T12(i), x.tau[2 * i]);
    EXPECT_EQ(x.T23(i), -x.tau[2 * i + 1]);
  }
  EXPECT_EQ(NewtonEulerSolution::reactionNames().size(), 72u);
  EXPECT_EQ(NewtonEulerSolution::reactionNames().front(), "chain1.F01x");
  EXPECT_EQ(NewtonEulerSolution::reactionNames()[4], "chain1.M01y");
  EXPECT_EQ(NewtonEulerSolution::reactionNames().back(), "chain3.M45y");
}

TEST(Rrrur3Statics, V12_TorquesAreThreeFoldSymmetric) {
  Parameters p = Parameters::thesis();
  p.platformCogAtCentre = true;
  const Model model(p);
  std::mt19937 rng(29);
  const Eigen::Matrix3d Rz120 = core::Rz(2.0 * M_PI / 3.0);
  int checked = 0;
  for (int n = 0; n < test::kRandomSamples; ++n) {
    JointVector q, qr;
    const PlatformPose pose = test::randomReachablePose(model, rng, q);
    try {
      qr = inverseKinematics(model, {Rz120 * pose.P, Rz120 * pose.R * Rz120.transpose()});
    } catch (const core::ModelError&) {
      continue;
    }
    NewtonEulerSolver solver;
    // F_e is body-fixed, so the rotated pose carries the rotated load.
    const Vector6d tau = statics(model, solver, q, thesisExternalLoad()).tau;
    const Vector6d tauR = statics(model, solver, qr, thesisExternalLoad()).tau;
    const double scale = std::max(1.0, tau.cwiseAbs().maxCoeff());  // as in expectAllFormsAgree
    for (int i = 0; i < kChains; ++i)
      EXPECT_LT((tauR.segment<2>(2 * ((i + 1) % 3)) - tau.segment<2>(2 * i)).cwiseAbs().maxCoeff(),
                kTorqueTolerance * scale);
    ++checked;
  }
  EXPECT_GE(checked, 100);
}

TEST(Rrrur3Statics, ParallelSingularityIsReported) {
  const Model model(Parameters::thesis());
  // A degenerate design with all three chains at the same azimuth and attachment: with equal
  // joint angles the three chains coincide, and their passive rows cannot hold a platform moment
  // about the common θ1413 axis: the reduced matrix is rank-deficient (type II).
  Parameters degenerate = Parameters::thesis();
  for (int i = 0; i < kChains; ++i) {
    degenerate.chain[i].beta10 = 0.0;
    degenerate.chain[i].beta1615 = M_PI;
  }
  const Model bad(degenerate);
  JointVector q;
  for (int i = 0; i < kChains; ++i) q.segment<6>(6 * i) << 0.1, 0.8, 0.9, -0.6, 0.2, 0.1;
  const MechanismLoads loads = computeLoads(bad, q, JointVector::Zero(), JointVector::Zero(), thesisExternalLoad());
  EXPECT_THROW(solveReduced(loads), ParallelSingular);
  NewtonEulerSolver solver;
  EXPECT_THROW(solver.solve(bad, loads), ParallelSingular);
  try {
    solveReduced(loads);
  } catch (const ParallelSingular& e) {
    EXPECT_NE(std::string(e.what()).find("type-II"), std::string::npos);
  }
  EXPECT_THROW(statics(model, solver, JointVector::Constant(NAN), thesisExternalLoad()), core::InvalidInputError);
}

}  // namespace
}  // namespace mechsim::rrrur3
