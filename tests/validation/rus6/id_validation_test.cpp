// rus6.md §10 tests 11, 12, 13, 16 along the thesis trajectory: the 78×78 thesis system against the
// production path, the whole-robot momentum balance, the power balance (both U-moment axes) and
// the plausibility of the torques.
#include <gtest/gtest.h>

#include "mechsim/rus6/energy.hpp"
#include "mechsim/rus6/inverse_dynamics.hpp"
#include "mechsim/rus6/thesis_dynamics.hpp"
#include "rus6_test_helpers.hpp"

namespace {

using namespace mechsim::rus6;
using namespace mechsim::rus6::test;

Eigen::VectorXd stackedReactions(const DynamicsResult& r) {
  Eigen::VectorXd x(15 * kLegs);
  for (int i = 0; i < kLegs; ++i) {
    const LegReactions& l = r.legs[i];
    x.segment<15>(15 * i) << l.F5, l.M5, l.F8, l.M8, l.F9;
  }
  return x;
}

double relative(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

Model modelWith(const char* set, double ft = 0, double mt = 0, double g = 9.81) {
  Parameters p = parameterSet(set);
  p.ft = ft;
  p.mt = mt;
  p.g = g;
  return Model(p);
}

TEST(Rus6IdValidation, ThesisSystemAndProductionPathAgree) {
  ThesisDynamics thesis;  // UMomentAxis::correct
  double worstTau = 0, worstReaction = 0;
  for (const char* set : {"default", "thesis"})
    for (const auto& [ft, mt] : {std::pair{0.0, 0.0}, std::pair{3.0, 0.7}}) {
      const Model model = modelWith(set, ft, mt);
      for (AssemblyMode mode : kModes)
        for (double t : sampleTimes()) {
          const IkSolution ik = solveTrajectory(model, t, mode);
          DynamicsResult a, b;
          thesis.solve(model, ik, toolLoadOf(model.parameters()), a);
          inverseDynamics(model, ik, toolLoadOf(model.parameters()), b);
          worstTau = std::max(worstTau, relative(a.tau, b.tau));
          worstReaction = std::max(worstReaction, relative(stackedReactions(a), stackedReactions(b)));
        }
    }
  // Two exact formulations of the same equations: they differ by LU round-off (cond ~1e3).
  EXPECT_LT(worstTau, 1e-9);
  EXPECT_LT(worstReaction, 1e-9);
}

TEST(Rus6IdValidation, WholeRobotMomentumBalance) {
  const Model model = modelWith("default", 3.0, 0.7);
  const Parameters& p = model.parameters();
  const Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ(), g = model.gravity();
  for (AssemblyMode mode : kModes)
    for (double t : sampleTimes(0.5)) {
      const IkSolution ik = solveTrajectory(model, t, mode);
      DynamicsResult r;
      inverseDynamics(model, ik, toolLoadOf(p), r);
      // Each body's m (a_G − g) and angular momentum rate about its CoM, summed about the origin.
      Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
      auto addBody = [&](double m, const Eigen::Matrix3d& I, const Eigen::Matrix3d& R, const Eigen::Vector3d& G,
                         const Eigen::Vector3d& aG, const Eigen::Vector3d& w, const Eigen::Vector3d& al) {
        const Eigen::Matrix3d Iw = R * I * R.transpose();
        force += m * (aG - g);
        moment += G.cross(m * (aG - g)) + Iw * al + w.cross(Iw * w);
      };
      Eigen::Vector3d baseForce = Eigen::Vector3d::Zero(), baseMoment = Eigen::Vector3d::Zero();
      for (int i = 0; i < kLegs; ++i) {
        const LegKinematics& k = ik.legs[i].k;
        const LegCentresOfMass c = legCentresOfMass(model, k);
        addBody(p.m2, p.I25, k.Q5, c.G2, c.aG2, k.omega2, k.alpha2);
        addBody(p.m3, p.I38, k.Q8, c.G3, c.aG3, k.omega3, k.alpha3);
        baseForce += r.legs[i].F5;
        baseMoment += k.A.cross(r.legs[i].F5) + r.legs[i].M5 + r.tau[i] * k.x4;
      }
      const PlatformMotion& m = ik.platform;
      const Eigen::Vector3d lf = m.Q * p.lf;
      addBody(p.mp, p.Ipp, m.Q, m.r, m.a, m.omega, m.alpha);
      addBody(p.mc, p.Icp, m.Q, m.r + lf, m.a + m.alpha.cross(lf) + m.omega.cross(m.omega.cross(lf)), m.omega,
              m.alpha);
      const Eigen::Vector3d Ft = -p.ft * e3, Mt = -p.mt * e3;
      force -= Ft;
      moment -= (m.r + m.Q * p.lt).cross(Ft) + Mt;
      // Independent of the per-leg back-substitution: round-off relative to the total weight.
      EXPECT_LT((baseForce - force).norm() / force.norm(), 1e-10) << "t=" << t;
      EXPECT_LT((baseMoment - moment).norm() / moment.norm(), 1e-10) << "t=" << t;
    }
}

// Σ t θ̇5 + F_t · v_t + M_t · ω_p at the IK state, and dE/dt by central differences of E(IK(t)).
struct PowerSample {
  double input, energyRate;
};
PowerSample power(const Model& model, const Vector6d& tau, double t, AssemblyMode mode, double duration,
                  double h = 1e-4) {
  const IkSolution ik = solveTrajectory(model, t, mode, IkLevel::acceleration, duration);
  double input = toolPower(model, ik.platform, toolLoadOf(model.parameters()));
  for (int i = 0; i < kLegs; ++i) input += tau[i] * ik.legs[i].k.thetaDot[0];
  auto E = [&](double s) {
    return mechanismEnergy(model, solveTrajectory(model, s, mode, IkLevel::velocity, duration)).total();
  };
  return {input, (E(t + h) - E(t - h)) / (2 * h)};
}

TEST(Rus6IdValidation, ActuatorPowerEqualsEnergyRate) {
  for (const auto& [ft, mt] : {std::pair{0.0, 0.0}, std::pair{3.0, 0.7}}) {
    const Model model = modelWith("default", ft, mt);
    for (AssemblyMode mode : kModes)
      for (double t : sampleTimes(0.1)) {
        if (t < 1e-4 || t > 10 - 1e-4) continue;  // E(t) is clamped outside [0, t_f]
        DynamicsResult r;
        inverseDynamics(model, solveTrajectory(model, t, mode), toolLoadOf(model.parameters()), r);
        const PowerSample s = power(model, r.tau, t, mode, 10.0);
        // dE/dt by central differences (h = 1e-4 s): truncation h²/6 |E'''| and round-off
        // 1e-16·E/h; relative to the gross power flow Σ|t θ̇5| so that dE/dt ≈ 0 stays meaningful.
        const IkSolution ik = solveTrajectory(model, t, mode);
        double scale = 1e-12;
        for (int i = 0; i < kLegs; ++i) scale += std::abs(r.tau[i] * ik.legs[i].k.thetaDot[0]);
        EXPECT_LT(std::abs(s.input - s.energyRate) / scale, 1e-6) << modeName(mode) << " t=" << t;
      }
  }
}

TEST(Rus6IdValidation, ThesisUMomentAxisDoesSpuriousWork) {
  // t_f = 1 s makes the motion fast enough for the spurious power to be measurable; g = 0 removes
  // the gravity power, which would otherwise dominate the scale of the comparison.
  const Model model = modelWith("default", 0, 0, 0.0);
  ThesisDynamics thesis(UMomentAxis::thesis);
  double largest = 0;
  for (AssemblyMode mode : kModes)
    for (double t : sampleTimes(0.05, 1.0)) {
      if (t < 0.1 || t > 0.9) continue;  // near the ends the power flow, the scale below, vanishes
      const IkSolution ik = solveTrajectory(model, t, mode, IkLevel::acceleration, 1.0);
      DynamicsResult r;
      thesis.solve(model, ik, ToolLoad{}, r);
      // h scaled with t_f, since the third derivative of E grows as 1/t_f^3.
      const PowerSample s = power(model, r.tau, t, mode, 1.0, 1e-5);
      double spurious = 0, scale = 1e-12;
      for (int i = 0; i < kLegs; ++i) {
        const LegKinematics& k = ik.legs[i].k;
        const double m8 = thesis.unknowns()[ThesisDynamics::kLegColumns * i + 9];
        spurious += m8 * k.thetaDot[1] * std::sin(k.theta[2]);
        scale += std::abs(r.tau[i] * k.thetaDot[0]);
      }
      largest = std::max(largest, std::abs(spurious) / scale);
      // Residual of the power balance = Σ m8 θ̇7 sin θ8, to the finite-difference accuracy above.
      EXPECT_LT(std::abs(s.input - s.energyRate - spurious) / scale, 1e-6) << modeName(mode) << " t=" << t;
    }
  EXPECT_GT(largest, 1e-5);  // measurable: ten times the 1e-6 resolution of the check
}

TEST(Rus6IdValidation, TorquesArePlausible) {
  const Model gravity = modelWith("default"), noGravity = modelWith("default", 0, 0, 0.0);
  const Model thesisSet = modelWith("thesis");
  ThesisDynamics correct, thesisAxis(UMomentAxis::thesis);
  double dynamicMax = 0, staticMax = 0, axisChange = 0, setChange = 0;
  for (double t : sampleTimes()) {
    DynamicsResult g, n, axis, set, c;
    const IkSolution ik = solveTrajectory(gravity, t, AssemblyMode::A);
    inverseDynamics(gravity, ik, {}, g);
    inverseDynamics(noGravity, ik, {}, n);
    inverseDynamics(thesisSet, ik, {}, set);
    correct.solve(gravity, ik, {}, c);
    thesisAxis.solve(gravity, ik, {}, axis);
    dynamicMax = std::max(dynamicMax, n.tau.cwiseAbs().maxCoeff());
    staticMax = std::max(staticMax, g.tau.cwiseAbs().maxCoeff());
    axisChange = std::max(axisChange, (axis.tau - c.tau).cwiseAbs().maxCoeff());
    setChange = std::max(setChange, (set.tau - g.tau).cwiseAbs().maxCoeff());
  }
  // Quasi-static motion: inertial torques are a small fraction of the gravity torques.
  EXPECT_LT(dynamicMax, 0.01 * staticMax);
  // The thesis U axis and the thesis inertias change the torques slightly, but not by zero.
  EXPECT_GT(axisChange, 1e-9 * staticMax);
  EXPECT_LT(axisChange, 0.01 * staticMax);
  EXPECT_GT(setChange, 1e-9 * staticMax);
  EXPECT_LT(setChange, 0.01 * staticMax);
}

}  // namespace
