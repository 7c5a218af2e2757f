// Forward-dynamics building blocks (rus6.md §7, §10 tests 17, 18 and the instantaneous inverse ↔
// forward consistency): refusal of non-physical inertias, constraint Jacobians against finite
// differences, the mass matrix, consistent initial values.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "mechsim/test/finite_difference.hpp"
#include "rus6_test_helpers.hpp"

namespace {

using namespace mechsim::rus6;
using namespace mechsim::rus6::test;
using System = ForwardDynamicsSystem;

TEST(Rus6ForwardDynamics, RefusesTheThesisSetAndNonPhysicalInertias) {
  const Model thesis = makeModel("thesis");
  try {
    System system(thesis, {});
    ADD_FAILURE() << "thesis set accepted";
  } catch (const mechsim::core::InvalidInputError& e) {
    const std::string why = e.what();
    EXPECT_NE(why.find("rus6 forward dynamics refused for parameter set 'thesis': platform inertia I_pp (verbatim "
                       "from the RUS thesis §3.12) is not positive definite, so the mass matrix is indefinite"),
              std::string::npos)
        << why;
  }
  Parameters p = parameterSet("default");
  p.Ipp = Eigen::Vector3d(0.01, 0.01, 0.05).asDiagonal();  // positive definite, breaks 0.05 ≤ 0.01 + 0.01
  const Model triangle(p);
  EXPECT_THROW(System(triangle, {}), mechsim::core::InvalidInputError);
}

struct State {
  Eigen::VectorXd q, v, vdot;
};
State trajectoryState(const Model& model, double t, AssemblyMode mode) {
  State s;
  System::pack(solveTrajectory(model, t, mode), s.q, s.v, s.vdot);
  return s;
}

TEST(Rus6ForwardDynamics, ConstraintJacobiansMatchFiniteDifferences) {
  const Model model = makeModel();
  const System system(model, {});
  for (AssemblyMode mode : kModes)
    for (double t : {0.0, 4.5, 8.0}) {
      State s = trajectoryState(model, t, mode);
      s.q.segment<4>(System::kQuaternion) *= 1.3;  // off the unit sphere: Φ depends on q̂ only
      Eigen::MatrixXd phiQ, J;
      system.constraintJacobians(s.q, phiQ, J);
      const Eigen::MatrixXd fd = mechsim::test::centralDifferenceJacobian(
          [&](const Eigen::VectorXd& q) {
            Eigen::VectorXd phi(System::kConstraints);
            system.constraints(q, phi);
            return phi;
          },
          s.q, 1e-6);
      // h = 1e-6: truncation ~h² and round-off ~1e-16/h on O(1) entries.
      EXPECT_LT((phiQ - fd).cwiseAbs().maxCoeff(), 1e-8);
      // J = Φ_q G (G: q̇ = G v), column by column through positionRate.
      Eigen::MatrixXd phiQG(System::kConstraints, System::kVelocities);
      for (int j = 0; j < System::kVelocities; ++j) {
        Eigen::VectorXd qdot(System::kPositions);
        system.positionRate(s.q, Eigen::VectorXd::Unit(System::kVelocities, j), qdot);
        phiQG.col(j) = phiQ * qdot;
      }
      EXPECT_LT((phiQG - J).cwiseAbs().maxCoeff(), 1e-12);  // exact identity up to round-off
      // Analytic J̇ v against the core's central difference (its error ~1e-10 relative).
      Eigen::VectorXd analytic(System::kConstraints), numeric(System::kConstraints);
      s.q.segment<4>(System::kQuaternion).normalize();
      system.jacobianRateTimesVelocity(s.q, s.v, analytic);
      system.mechsim::core::ConstrainedSystem::jacobianRateTimesVelocity(s.q, s.v, numeric);
      EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-9 * std::max(1e-6, analytic.cwiseAbs().maxCoeff()));
    }
}

TEST(Rus6ForwardDynamics, InputForcesAreTheResidualDifference) {
  // B u (the jumps of the held torques) against the residual without and with u, ConstrainedSystem's
  // default: the same dynamics pass on both sides, so they differ by the rounding of |Q*| ~ 1 N·m.
  const Model model = makeModel();
  const System system(model, {});
  const State s = trajectoryState(model, 4.5, AssemblyMode::A);
  const Eigen::VectorXd u = (Eigen::VectorXd(6) << 0.3, -0.2, 0.1, 0.7, -0.5, 0.25).finished();
  Eigen::VectorXd Bu(System::kVelocities), byResidual(System::kVelocities);
  system.inputForces(0.0, s.q, s.v, u, Bu);
  system.mechsim::core::ConstrainedSystem::inputForces(0.0, s.q, s.v, u, byResidual);
  EXPECT_LT((Bu - byResidual).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_EQ(Bu[3], u[1]);  // the torque of crank 2 drives its angle θ_2
}

TEST(Rus6ForwardDynamics, MassMatrixIsSymmetricPositiveDefinite) {
  const Model model = makeModel();
  const System system(model, {});
  const State s = trajectoryState(model, 4.5, AssemblyMode::A);
  Eigen::MatrixXd M;
  system.massMatrix(s.q, M);
  // Virtual-power projection of every body: symmetric up to round-off.
  EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12 * M.cwiseAbs().maxCoeff());
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success);
  // The block-coloured passes give the default's column-by-column differences bit for bit.
  Eigen::MatrixXd byColumns;
  system.mechsim::core::ConstrainedSystem::massMatrix(s.q, byColumns);
  EXPECT_EQ(M, byColumns);
  // ½ vᵀ M v is the kinetic energy (g = 0 removes the potential).
  Parameters p = parameterSet("default");
  p.g = 0;
  const Model free(p);
  EXPECT_NEAR(0.5 * s.v.dot(M * s.v), System(free, {}).energy(s.q, s.v), 1e-12 * s.v.dot(M * s.v));
}

TEST(Rus6ForwardDynamics, ConsistentInitialValuesFromIk) {
  const Model model = makeModel();
  for (AssemblyMode mode : kModes) {
    // At rest at home under the static torques: residual, v̇ = 0 and λ = F9.
    const IkSolution home = solveHome(model, mode);
    DynamicsResult statics;
    inverseDynamics(model, home, {}, statics);
    ForwardSimulation atRest(model, {}, constantTorques(statics.tau));
    atRest.start(0.0, home);  // throws if the residual exceeds 1e-10
    EXPECT_LE(atRest.residualNorm(), 1e-10);
    const int nq = System::kPositions, nv = System::kVelocities;
    EXPECT_LT(atRest.yp().segment(nq, nv).cwiseAbs().maxCoeff(), 1e-10);  // rad/s², m/s²: round-off of the solve
    double scale = 0, worst = 0;
    for (int i = 0; i < kLegs; ++i) {
      scale = std::max(scale, statics.legs[i].F9.cwiseAbs().maxCoeff());
      worst = std::max(worst, (atRest.y().segment<3>(nq + nv + 3 * i) - statics.legs[i].F9).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst, 1e-9 * scale);  // λ_i is the S-joint force F9 (rus6.md §7.2)
    // On the trajectory at 4.5 s with its inverse-dynamics torques.
    const IkSolution moving = solveTrajectory(model, 4.5, mode);
    ForwardSimulation onPath(model, {}, constantTorques(trajectoryTorques(model, 4.5, mode)));
    onPath.start(4.5, moving);
    EXPECT_LE(onPath.residualNorm(), 1e-10);
  }
}

TEST(Rus6ForwardDynamics, AccelerationsUnderInverseDynamicsTorquesEqualIkAccelerations) {
  for (const auto& [ft, mt] : {std::pair{0.0, 0.0}, std::pair{3.0, 0.7}}) {
    Parameters p = parameterSet("default");
    p.ft = ft;
    p.mt = mt;
    const Model model(p);
    const System system(model, toolLoadOf(p));
    const mechsim::core::GglDae dae(system);
    for (AssemblyMode mode : kModes)
      for (double t : sampleTimes(0.5)) {
        const State s = trajectoryState(model, t, mode);
        Eigen::VectorXd vdot, lambda;
        dae.accelerations(t, s.q, s.v, trajectoryTorques(model, t, mode), vdot, lambda);
        // Saddle-point solve of a well-conditioned system: round-off relative to the largest
        // acceleration (with a floor of 1e-3 for the near-rest ends of the trajectory).
        EXPECT_LT((vdot - s.vdot).cwiseAbs().maxCoeff(), 1e-8 * std::max(1e-3, s.vdot.cwiseAbs().maxCoeff()))
            << modeName(mode) << " t=" << t;
      }
  }
}

}  // namespace

namespace {

using namespace mechsim::rus6;
using namespace mechsim::rus6::test;

TEST(Rus6ForwardDynamics, StructuredJacobianMatchesPlainDifferenceQuotients) {
  const Model model = makeModel();
  const IkSolution ik = solveTrajectory(model, 4.5, AssemblyMode::B);
  ForwardSimulation sim(model, {}, constantTorques(trajectoryTorques(model, 4.5, AssemblyMode::B)));
  sim.start(4.5, ik);
  Eigen::VectorXd y = sim.y(), yp = sim.yp();
  y.tail(ForwardSimulation::kSize - ForwardSimulation::kDaeSize + 18).setConstant(0.3);  // nonzero μ and W
  const double cj = 250.0;
  Eigen::MatrixXd structured(ForwardSimulation::kSize, ForwardSimulation::kSize);
  sim.jacobian(4.5, cj, y, yp, structured);
  // Column by column: central differences along (e_j, cj e_j).
  Eigen::MatrixXd plain(ForwardSimulation::kSize, ForwardSimulation::kSize);
  Eigen::VectorXd rp(ForwardSimulation::kSize), rm(ForwardSimulation::kSize);
  for (int j = 0; j < ForwardSimulation::kSize; ++j) {
    const double h = 1e-6;
    Eigen::VectorXd yP = y, ypP = yp, yM = y, ypM = yp;
    yP[j] += h, ypP[j] += cj * h, yM[j] -= h, ypM[j] -= cj * h;
    sim.residual(4.5, yP, ypP, rp);
    sim.residual(4.5, yM, ypM, rm);
    plain.col(j) = (rp - rm) / (2 * h);
  }
  // Forward differences (√ε steps) inside the structured one: ~1e-7 relative to the column scale.
  EXPECT_LT((structured - plain).cwiseAbs().maxCoeff(), 1e-6 * plain.cwiseAbs().maxCoeff());
}

}  // namespace
