// Forward dynamics integrated by IDA (rus6.md §10 tests 19–22 and the forward-dynamics
// tests): energy conservation, energy = work, constraint drift, holding torques at home, and the
// inverse → forward round trip along the thesis trajectory.
#include <gtest/gtest.h>

#include "rus6_test_helpers.hpp"

namespace {

using namespace mechsim::rus6;
using namespace mechsim::rus6::test;
using System = ForwardDynamicsSystem;

Model modelWithGravity(double g) {
  Parameters p = parameterSet("default");
  p.g = g;
  return Model(p);
}

SimulationOptions tight(double rtol = 1e-10) {
  SimulationOptions o;
  o.relativeTolerance = rtol;
  o.positionTolerance = 1e-12;
  o.velocityTolerance = 1e-12;
  return o;
}

// Test 21: drift bounds, checked at every output point of tests 19, 20 and 22. The outputs are
// interpolated (advanceTo with a horizon), since landing IDA on each one forces tiny last steps.
// The bound on the GGL multiplier is 1e-7 m/s, not the 1e-9 first planned in rus6.md §10 test 21: μ absorbs
// the BDF local error in the constraint directions, μ ≈ LTE/h ≤ (rtol·|q| + atol)/h ≈ 2e-8 m/s at rtol 1e-10
// and the h ≈ 1.5 ms IDA takes, and the corrector converges it only to a fraction of its tolerance. The
// monitor reports μ* (GglDae::convergedDriftMultiplier), the multiplier of IDA's (q, q̇, v) without
// the Newton error of the μ iterate; measured max |μ*| 3.9e-8 (free fall), the iterate 4.6e-7.
void expectSmallDrift(const ForwardSimulation& sim) {
  const Monitor m = sim.monitor();
  EXPECT_LE(m.positionResidual, 1e-9) << "t=" << sim.time();
  EXPECT_LE(m.normResidual, 1e-10) << "t=" << sim.time();
  EXPECT_LE(m.velocityResidual, 1e-8) << "t=" << sim.time();
  EXPECT_LE(m.multiplierNorm, 1e-7) << "t=" << sim.time();
}

// Test 19: τ = 0, gravity on, falling from rest at home for 0.1 s.
double fallingEnergyError(double rtol) {
  const Model model = makeModel();
  ForwardSimulation sim(model, {}, constantTorques(Vector6d::Zero()), tight(rtol));
  sim.start(0.0, solveHome(model, AssemblyMode::A));
  const double e0 = sim.monitor().energy;
  double worst = 0;
  for (int k = 1; k <= 20; ++k) {
    sim.advanceTo(0.005 * k, 0.1);
    worst = std::max(worst, std::abs(sim.monitor().energy - e0));
    if (rtol <= 1e-10) expectSmallDrift(sim);
  }
  const IkSolution end = sim.state();
  for (const LegSolution& leg : end.legs) EXPECT_FALSE(leg.deadCentre);
  EXPECT_GT((end.platform.r - Eigen::Vector3d(0, 0, 0.3)).norm(), 1e-3);  // it really falls
  return worst;
}

TEST(Rus6ForwardDynamicsValidation, EnergyIsConservedInFreeFall) {
  const Model model = makeModel();
  const double bound = 1e-6 * model.totalMass() * model.parameters().g * model.leg(0).d9;
  const double loose = fallingEnergyError(1e-8), strict = fallingEnergyError(1e-10);
  EXPECT_LE(strict, bound);
  EXPECT_LT(strict, loose);  // the error shrinks as rtol is tightened
}

TEST(Rus6ForwardDynamicsValidation, KineticEnergyIsConservedWithoutGravity) {
  const Model model = modelWithGravity(0.0);
  ForwardSimulation sim(model, {}, constantTorques(Vector6d::Zero()), tight());
  sim.start(0.0, solveHome(model, AssemblyMode::A, {0.01, 0.02, -0.01}, {0.02, 0.01, 0.03}));
  const double t0 = sim.monitor().energy;
  ASSERT_GT(t0, 0.0);
  for (int k = 1; k <= 20; ++k) {
    sim.advanceTo(0.05 * k, 1.0);
    EXPECT_LE(std::abs(sim.monitor().energy - t0), 1e-7 * t0) << "t=" << sim.time();
    expectSmallDrift(sim);
  }
}

TEST(Rus6ForwardDynamicsValidation, EnergyChangeEqualsInputWork) {
  const Model model = makeModel();
  const IkSolution home = solveHome(model, AssemblyMode::A);
  DynamicsResult statics;
  inverseDynamics(model, home, {}, statics);
  const Vector6d hold = statics.tau;
  ForwardSimulation sim(
      model, {},
      [hold](double t, mechsim::core::ConstVectorRef, mechsim::core::ConstVectorRef) {
        return Vector6d(hold + Vector6d::Constant(0.1 * std::sin(2 * M_PI * t)));
      },
      tight());
  sim.start(0.0, home);
  const double e0 = sim.monitor().energy;
  double largestWork = 0;
  std::vector<std::pair<double, double>> samples;
  for (int k = 1; k <= 20; ++k) {
    sim.advanceTo(0.025 * k, 0.5);
    const Monitor m = sim.monitor();
    samples.push_back({m.energy - e0, m.work});
    largestWork = std::max(largestWork, std::abs(m.work));
    expectSmallDrift(sim);
  }
  ASSERT_GT(largestWork, 0.0);
  // W(t) is integrated by IDA with the state; relative to the largest work done over the run.
  for (const auto& [dE, W] : samples) EXPECT_LE(std::abs(dE - W), 1e-6 * largestWork);
}

TEST(Rus6ForwardDynamicsValidation, HoldingTorquesKeepThePlatformAtHome) {
  const Model model = makeModel();
  for (AssemblyMode mode : kModes) {
    const IkSolution home = solveHome(model, mode);
    DynamicsResult statics;
    inverseDynamics(model, home, {}, statics);
    const Vector6d hold = statics.tau;
    {  // Open loop: the held pose is unstable, so only 0.25 s.
      ForwardSimulation sim(model, {}, constantTorques(hold), tight());
      sim.start(0.0, home);
      for (int k = 1; k <= 10; ++k) {
        sim.advanceTo(0.025 * k);
        EXPECT_LT((sim.state().platform.r - home.platform.r).norm(), 1e-8) << modeName(mode) << " t=" << sim.time();
      }
    }
    // With a weak joint PD on θ5 (inside the residual) for 2 s; its correction must stay tiny.
    Vector6d theta5;
    for (int i = 0; i < kLegs; ++i) theta5[i] = home.legs[i].k.theta[0];
    const double kp = 100, kd = 10;  // N·m/rad, N·m·s/rad: enough to outpace the open-loop divergence
    double largestCorrection = 0;
    SimulationOptions withFeedback = tight();
    withFeedback.torqueDependsOnState = true;
    ForwardSimulation sim(
        model, {},
        [&](double, mechsim::core::ConstVectorRef q, mechsim::core::ConstVectorRef v) {
          Vector6d correction;
          for (int i = 0; i < kLegs; ++i) correction[i] = kp * (theta5[i] - q[3 * i]) - kd * v[3 * i];
          largestCorrection = std::max(largestCorrection, correction.cwiseAbs().maxCoeff());
          return Vector6d(hold + correction);
        },
        withFeedback);
    sim.start(0.0, home);
    for (int k = 1; k <= 20; ++k) {
      sim.advanceTo(0.1 * k);
      EXPECT_LT((sim.state().platform.r - home.platform.r).norm(), 1e-8) << modeName(mode) << " t=" << sim.time();
    }
    EXPECT_LT(largestCorrection, 1e-6 * hold.cwiseAbs().minCoeff()) << modeName(mode);
  }
}

TEST(Rus6ForwardDynamicsValidation, OpenLoopInverseDynamicsTorquesFollowTheTrajectory) {
  const Model model = makeModel();
  for (AssemblyMode mode : kModes)
    for (double t0 : {0.0, 4.5}) {
      ForwardSimulation sim(
          model, {},
          [&](double t, mechsim::core::ConstVectorRef, mechsim::core::ConstVectorRef) {
            return trajectoryTorques(model, t, mode);  // at IDA's own times, no sample-and-hold
          },
          tight());
      sim.start(t0, solveTrajectory(model, t0, mode));
      for (int k = 1; k <= 20; ++k) {
        const double t = t0 + 0.025 * k;
        sim.advanceTo(t, t0 + 0.5);
        const PoseError e = poseError(sim.state().platform, solveTrajectory(model, t, mode).platform);
        EXPECT_LE(e.position, 1e-6) << modeName(mode) << " t=" << t;
        EXPECT_LE(e.orientation, 1e-5) << modeName(mode) << " t=" << t;
        expectSmallDrift(sim);
      }
    }
}

}  // namespace
