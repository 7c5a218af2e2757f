// rus6.md §10 tests 14 and 15: statics at the home pose and the affine dependence on the tool loads.
#include <gtest/gtest.h>

#include "mechsim/rus6/inverse_dynamics.hpp"
#include "mechsim/rus6/thesis_dynamics.hpp"
#include "rus6_test_helpers.hpp"

namespace {

using namespace mechsim::rus6;
using namespace mechsim::rus6::test;

Model modelWith(const char* set, double ft, double mt, double g = 9.81) {
  Parameters p = parameterSet(set);
  p.ft = ft;
  p.mt = mt;
  p.g = g;
  return Model(p);
}

DynamicsResult atHome(const Model& model, AssemblyMode mode) {
  PlatformMotion m;
  m.r = {0, 0, 0.3};
  IkSolution ik;
  inverseKinematics(model, m, assemblyBranch(mode), IkLevel::acceleration, ik);
  DynamicsResult r;
  inverseDynamics(model, ik, toolLoadOf(model.parameters()), r);
  return r;
}

TEST(Rus6Statics, HomePoseTorquesAndVerticalForces) {
  for (AssemblyMode mode : kModes)
    for (double ft : {0.0, 3.0}) {
      const Model model = modelWith("default", ft, 0.0);
      const DynamicsResult r = atHome(model, mode);
      const double scale = r.tau.cwiseAbs().maxCoeff();
      ASSERT_GT(scale, 0.1);  // gravity torques are of order N·m
      for (int i = 0; i < kLegs; i += 2) {
        // Symmetry makes these exact up to round-off (1e-12 relative).
        EXPECT_NEAR(r.tau[i], -r.tau[i + 1], 1e-12 * scale);
        EXPECT_NEAR(r.tau[i], r.tau[0], 1e-12 * scale);
        EXPECT_NEAR(r.tau[i + 1], r.tau[1], 1e-12 * scale);
      }
      const Parameters& p = model.parameters();
      const double share = ((p.mp + p.mc) * p.g + ft) / 6;  // each S joint carries a sixth of platform + tool
      for (int i = 0; i < kLegs; ++i) EXPECT_NEAR(r.legs[i].F9.z(), share, 1e-12 * share);
    }
}

TEST(Rus6Statics, ParameterSetsGiveIdenticalStaticTorquesLinearInG) {
  for (AssemblyMode mode : kModes) {
    const DynamicsResult d = atHome(modelWith("default", 0, 0), mode);
    const DynamicsResult t = atHome(modelWith("thesis", 0, 0), mode);
    const DynamicsResult twice = atHome(modelWith("default", 0, 0, 2 * 9.81), mode);
    const double scale = d.tau.cwiseAbs().maxCoeff();
    // At rest the inertias do not enter; round-off only.
    EXPECT_LT((d.tau - t.tau).cwiseAbs().maxCoeff(), 1e-12 * scale);
    EXPECT_LT((twice.tau - 2 * d.tau).cwiseAbs().maxCoeff(), 1e-12 * scale);
  }
}

TEST(Rus6Statics, TorquesAreAffineInTheToolLoads) {
  const Model base = makeModel();
  for (double t : {0.0, 3.3, 6.1}) {
    const IkSolution ik = solveTrajectory(base, t, AssemblyMode::A);
    auto tau = [&](double ft, double mt) {
      DynamicsResult r;
      inverseDynamics(base, ik, ToolLoad{ft, mt}, r);
      return Vector6d(r.tau);
    };
    const double scale = tau(0, 0).cwiseAbs().maxCoeff();
    // τ(2f) − τ(f) = τ(f) − τ(0): linear dynamics, round-off only.
    EXPECT_LT(((tau(6, 0) - tau(3, 0)) - (tau(3, 0) - tau(0, 0))).cwiseAbs().maxCoeff(), 1e-12 * scale);
    EXPECT_LT(((tau(0, 1.4) - tau(0, 0.7)) - (tau(0, 0.7) - tau(0, 0))).cwiseAbs().maxCoeff(), 1e-12 * scale);
    ThesisDynamics thesis;
    DynamicsResult r0, r1, r2;
    thesis.solve(base, ik, ToolLoad{0, 0}, r0);
    thesis.solve(base, ik, ToolLoad{3, 0.7}, r1);
    thesis.solve(base, ik, ToolLoad{6, 1.4}, r2);
    EXPECT_LT(((r2.tau - r1.tau) - (r1.tau - r0.tau)).cwiseAbs().maxCoeff(), 1e-11 * scale);  // LU of 78×78
  }
}

}  // namespace
