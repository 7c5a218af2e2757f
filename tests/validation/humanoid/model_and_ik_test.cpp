// Humanoid model build (V1, V6, V7, V36) and leg IK (V8, V10, V11, V12).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "humanoid_test_util.hpp"
#include "mechsim/core/error.hpp"
#include "mechsim/core/tree_energy.hpp"
#include "mechsim/core/tree_jacobian.hpp"
#include "mechsim/humanoid/gait.hpp"
#include "mechsim/test/finite_difference.hpp"

namespace mechsim::test {
namespace {

using namespace humanoid;

TEST(HumanoidModel, MassTableAndZeroPoseComposite) {
  const HumanoidModel model;
  // humanoid.md §6.2 masses sum to 60.0000 kg (printed to 0.1 g): exact up to round-off.
  EXPECT_NEAR(model.tree().totalMass(), 60.0, 1e-12);
  core::TreeData d(model.tree());
  const Eigen::VectorXd q = model.tree().neutralConfiguration();
  core::forwardKinematics(model.tree(), d, q, Eigen::VectorXd::Zero(kNv));
  const Eigen::Vector3d com = core::centerOfMass(model.tree(), d);
  // humanoid.md V6 prints the CoM to 1e-5 m: half a unit of the last digit.
  EXPECT_NEAR(com.x(), 0.00217, 5e-6);
  EXPECT_NEAR(com.y(), 0.0, 1e-15);
  EXPECT_NEAR(com.z(), 0.01650, 5e-6);
  // Composite inertia about the whole-body CoM: Σ I_G + m (|r|² 1 − r rᵀ); humanoid.md V6 prints 4 digits.
  Eigen::Matrix3d Ic = Eigen::Matrix3d::Zero();
  for (int k = 0; k < kBodyCount; ++k) {
    const auto& b = model.tree().body(k).inertia;
    const Eigen::Vector3d r = d.com[static_cast<std::size_t>(k)] - com;
    Ic += b.inertia + b.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  EXPECT_NEAR(Ic(0, 0), 9.943, 1e-3);
  EXPECT_NEAR(Ic(1, 1), 8.411, 1e-3);
  EXPECT_NEAR(Ic(2, 2), 1.784, 1e-3);
}

TEST(HumanoidModel, ZeroPoseNamedPoints) {
  const HumanoidModel model;
  core::TreeData d(model.tree());
  core::forwardKinematics(model.tree(), d, model.tree().neutralConfiguration());
  // Exact sums of the table lengths: round-off only.
  for (Side s : {Side::left, Side::right}) {
    const double y = sideSign(s) * 0.2107;
    const LegPoints p = legPoints(model, d, s);
    EXPECT_LT((p.hip - Eigen::Vector3d(0, y, 0)).norm(), 1e-15);
    EXPECT_LT((p.knee - Eigen::Vector3d(0, y, -0.466)).norm(), 1e-15);
    EXPECT_LT((p.ankle - Eigen::Vector3d(0, y, -0.804)).norm(), 1e-15);
    EXPECT_LT((p.toeCg - Eigen::Vector3d(0.203, y, -0.889)).norm(), 1e-15);
    EXPECT_LT((p.sole - Eigen::Vector3d(0, y, -0.889)).norm(), 1e-15);
    const int arm = model.tree().findBody(std::string(sideName(s)) + ".upper_arm");
    const int forearm = model.tree().findBody(std::string(sideName(s)) + ".forearm");
    EXPECT_LT((d.p[static_cast<std::size_t>(arm)] - Eigen::Vector3d(0, y, 0.4995)).norm(), 1e-15);
    const Eigen::Vector3d hand = d.p[static_cast<std::size_t>(forearm)] + Eigen::Vector3d(0, 0, -0.2525);
    EXPECT_LT((hand - Eigen::Vector3d(0, y, -0.0175)).norm(), 1e-15);
  }
}

TEST(HumanoidParameters, OverridesMirrorAndReject) {
  HumanoidParameters p = HumanoidParameters::defaults();
  p.set("body.left.thigh.com", {0.01, 0.02, -0.2});
  const int lt = 2, rt = 9;
  EXPECT_EQ(p.bodies[rt].com, Eigen::Vector3d(0.01, -0.02, -0.2));  // mirrored: y negated
  p.set("body.left.thigh.inertia", {0.2, 0.2, 0.04, 0.01, 0.0, 0.003});
  EXPECT_EQ(p.bodies[rt].inertia(0, 1), -0.01);
  EXPECT_EQ(p.bodies[rt].inertia(1, 2), -0.003);
  EXPECT_EQ(p.bodies[lt].inertia(0, 1), 0.01);
  EXPECT_THROW(p.set("geom.z99", 1.0), core::InvalidInputError);
  EXPECT_THROW(p.set("body.left.thigh.mass", -1.0), core::InvalidInputError);
  EXPECT_THROW(p.set("body.left.thigh.inertia", {1.0, 1.0, 3.0, 0, 0, 0}), core::InvalidInputError);
  p.set("body.left.ankle_ghost.mass", 0.0);  // exactly zero mass and inertia is allowed
  HumanoidParameters q = HumanoidParameters::defaults();
  q.set("mass.total", 72.0);
  EXPECT_NEAR(HumanoidModel(q).tree().totalMass(), 72.0, 1e-12);
  EXPECT_NEAR(q.bodies[2].inertia(0, 0), 1.997e-1 * 1.2, 1e-15);

  const std::string path = ::testing::TempDir() + "humanoid_params.yaml";
  std::ofstream(path) << "mass.total: 66\nbody.left.shank.mass: 3.0\nbody.right.shank.mass: 2.0\ngeom.z65: 0.5\n"
                         "id.mode: thesis\n";
  HumanoidParameters f = HumanoidParameters::defaults();
  f.loadFile(path);
  EXPECT_EQ(f.bodies[3].mass, 3.0);
  EXPECT_EQ(f.bodies[10].mass, 2.0);  // the file's right key wins over mirroring
  EXPECT_EQ(f.z65, 0.5);
  EXPECT_EQ(f.idMode, IdMode::thesis);
  EXPECT_NEAR(f.bodies[2].mass, 8.496 * 1.1, 1e-12);
  std::ofstream(path) << "geom.z65: 0.5\nbogus.key: 1\n";
  try {
    HumanoidParameters g = HumanoidParameters::defaults();
    g.loadFile(path);
    FAIL() << "unknown key accepted";
  } catch (const core::InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find(":2:"), std::string::npos) << e.what();  // file:line
    EXPECT_NE(std::string(e.what()).find("bogus.key"), std::string::npos) << e.what();
  }
  EXPECT_NE(HumanoidParameters::defaults().echo().find("geom.z65: 0.46600000000000003"), std::string::npos);
}

class IkRoundTrip : public ::testing::TestWithParam<FootPoint> {};

TEST_P(IkRoundTrip, RandomReachable3DPoses) {
  HumanoidParameters p = HumanoidParameters::defaults();
  p.ikFootPoint = GetParam();
  const HumanoidModel model(p);
  core::TreeData d(model.tree());
  LegIk ik(model);
  std::mt19937 rng(5);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kNv);
  double worst = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::VectorXd q = randomHumanoidState(rng);
    const IkTarget t = targetFromState(model, d, q, zero, zero);
    Eigen::VectorXd qs, vs, as;
    ik.solve(t, IkLevel::position, qs, vs, as);
    Eigen::VectorXd diff = qs.tail<kJoints>() - q.tail<kJoints>();
    for (int i = 0; i < kJoints; ++i) diff[i] = std::remainder(diff[i], 2 * M_PI);
    worst = std::max(worst, diff.cwiseAbs().maxCoeff());
  }
  // Closed form (acos/asin/atan2 of FK output): 1e-12 rad is the required bound; acos near its
  // ends loses digits, which the θ_76 ∈ [0.2, 2.4] sampling keeps away from.
  EXPECT_LT(worst, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(FootPoints, IkRoundTrip, ::testing::Values(FootPoint::ankle, FootPoint::toeCg),
                         [](const auto& info) { return info.param == FootPoint::ankle ? "ankle" : "toe_cg"; });

TEST(LegIk, RatesAndAccelerationsInvertTheForwardRecursion) {
  // Random 3D motions: the target twists/accelerations come from the tree's forward recursion, so
  // IK must return the original ν and ν̇ (two independent routes: Jacobian solve vs recursion).
  const HumanoidModel model;
  core::TreeData d(model.tree());
  LegIk ik(model);
  std::mt19937 rng(6);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = randomHumanoidState(rng);
    Eigen::VectorXd v = Eigen::VectorXd::Random(kNv), a = Eigen::VectorXd::Random(kNv);
    v[12] = v[19] = a[12] = a[19] = 0.0;  // locked toes
    const IkTarget t = targetFromState(model, d, q, v, a);
    Eigen::VectorXd qs, vs, as;
    ik.solve(t, IkLevel::acceleration, qs, vs, as);
    // 6×6 solves with condition number up to ~1e3 in the sampled set: 1e-9 relative.
    EXPECT_LT(relativeError(vs, v), 1e-9) << trial;
    EXPECT_LT(relativeError(as, a), 1e-9) << trial;
  }
}

TEST(LegIk, RatesMatchCentralDifferencesAlongTheGait) {
  for (GaitDatum datum : {GaitDatum::A1, GaitDatum::A2}) {
    const HumanoidModel model;
    LegIk ik(model);
    GaitParameters gp;
    gp.datum = datum;
    const Gait gait(gp);
    auto solve = [&](double t, IkLevel level, Eigen::VectorXd& q, Eigen::VectorXd& v, Eigen::VectorXd& a) {
      const GaitSample g = gait.sample(t);
      const IkTarget target = g.ikTarget();
      ik.solve(target, level, q, v, a);
    };
    for (double t : {0.05, 0.13, 0.25, 0.37, 0.61, 0.77, 0.93}) {
      Eigen::VectorXd q, v, a;
      solve(t, IkLevel::acceleration, q, v, a);
      auto angles = [&](double s) {
        Eigen::VectorXd qs, vs, as;
        solve(s, IkLevel::position, qs, vs, as);
        return Eigen::VectorXd(qs.tail<kJoints>());
      };
      auto rates = [&](double s) {
        Eigen::VectorXd qs, vs, as;
        solve(s, IkLevel::velocity, qs, vs, as);
        return Eigen::VectorXd(vs.tail<kJoints>());
      };
      // h = 1e-6 s (humanoid.md §8.3): truncation ~1e-12·|θ'''|, round-off ~1e-16/1e-6 = 1e-10; 1e-7 bound.
      EXPECT_LT((centralDifference(angles, t, 1e-6) - v.tail<kJoints>()).cwiseAbs().maxCoeff(), 1e-7) << t;
      EXPECT_LT((centralDifference(rates, t, 1e-6) - a.tail<kJoints>()).cwiseAbs().maxCoeff(), 1e-7) << t;
    }
  }
}

TEST(LegIk, ClosedFormDeterminantMatchesNumerical) {
  const HumanoidModel model;
  core::TreeData d(model.tree());
  std::mt19937 rng(8);
  const double L1 = 0.466, L2 = 0.338;
  Eigen::MatrixXd J;
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd q = randomHumanoidState(rng);
    core::forwardKinematics(model.tree(), d, q);
    const auto& leg = model.leg(Side::left);
    core::pointJacobian(model.tree(), d, leg.toes, d.p[static_cast<std::size_t>(leg.ankleGhost)], J);
    const double t54 = q[8], t76 = q[9], t109 = q[11];
    const double closed = -L1 * L2 * std::sin(t76) * std::cos(t54) * (L1 + L2 * std::cos(t76)) * std::cos(t109);
    // 6×6 LU determinant of O(1) entries: round-off ~1e-15; 1e-12 as humanoid.md §8.3 states.
    EXPECT_NEAR(J.middleCols<6>(leg.v0).determinant(), closed, 1e-12);
  }
}

TEST(LegIk, PlanarGaitAndThesisAnglesAtZero) {
  struct Expected {
    GaitDatum datum;
    double left[3], right[3];
  };
  // humanoid.md §9.6 reference angles (rad, 6 decimals).
  const Expected cases[] = {{GaitDatum::A1, {-0.496435, 0.710955, -0.214520}, {-0.096449, 0.710955, -0.614506}},
                            {GaitDatum::A2, {-0.708762, 1.179562, -0.470800}, {-0.258510, 1.179562, -0.921052}}};
  const HumanoidModel model;
  LegIk ik(model);
  for (const auto& c : cases) {
    GaitParameters gp;
    gp.datum = c.datum;
    const Gait gait(gp);
    for (double t = 0.0; t <= 1.0; t += 0.01) {
      const GaitSample g = gait.sample(t);
      const IkTarget target = g.ikTarget();
      Eigen::VectorXd q, v, a;
      ik.solve(target, IkLevel::velocity, q, v, a);
      for (int leg = 0; leg < 2; ++leg) {
        const int i = 7 + 7 * leg;
        // Planar inputs: the frontal angles vanish to round-off (atan2/asin of exact zeros).
        EXPECT_LT(std::abs(q[i + 1]) + std::abs(q[i + 4]) + std::abs(q[i + 5]), 1e-14) << t;
        EXPECT_LT(std::abs(q[i] + q[i + 2] + q[i + 3]), 1e-14) << t;
      }
      if (t == 0.0) {
        for (int j = 0; j < 3; ++j) {
          const int idx[3] = {0, 2, 3};
          EXPECT_NEAR(q[7 + idx[j]], c.left[j], 1e-6);  // humanoid.md §9.6 prints 6 decimals
          EXPECT_NEAR(q[14 + idx[j]], c.right[j], 1e-6);
        }
        if (c.datum == GaitDatum::A1) {
          const double lr[3] = {0.530091, 1.105080, -1.635172}, rr[3] = {1.435687, -1.105080, -0.330607};
          const int idx[3] = {0, 2, 3};
          for (int j = 0; j < 3; ++j) {
            EXPECT_NEAR(v[6 + idx[j]], lr[j], 1e-6);
            EXPECT_NEAR(v[13 + idx[j]], rr[j], 1e-6);
          }
        }
      }
    }
  }
}

TEST(LegIk, ErrorsNameTheLegAndTheReason) {
  const HumanoidModel model;
  LegIk ik(model);
  auto target = [](double ankleZ, double ankleY) {
    IkTarget t;
    t.pelvis.position = {0, 0, 0};
    t.foot[0].position = {0, 0.2107, -0.804};
    t.foot[1].position = {0.2, -0.2107 + ankleY, ankleZ};
    return t;
  };
  auto expectError = [&](const IkTarget& t, IkLevel level, const std::string& reason) {
    Eigen::VectorXd q, v, a;
    try {
      ik.solve(t, level, q, v, a);
      ADD_FAILURE() << "no error for " << reason;
    } catch (const core::ModelError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("right leg"), std::string::npos) << m;
      EXPECT_NE(m.find(reason), std::string::npos) << m;
    }
  };
  Eigen::VectorXd q, v, a;
  IkTarget t = target(-0.79, 0.0);  // D = 0.81 > 0.804
  t.foot[1].position = {0.0, -0.2107, -0.81};
  expectError(t, IkLevel::position, "out of reach");
  t.foot[1].position = {0.0, -0.2107, -0.1};
  expectError(t, IkLevel::position, "target too close");
  t.foot[1].position = {0.0, -0.2107 + 0.6, -0.1};  // D = 0.608 m but |d_y| = 0.6 > |v_z| = 0.508
  expectError(t, IkLevel::position, "hip roll out of range");
  // The left leg is exactly straight (D = 0.804): knee singular for rates, warning for positions.
  std::string warning;
  t = target(-0.6, 0.0);
  ik.solve(t, IkLevel::position, q, v, a, &warning);
  EXPECT_NE(warning.find("left leg: knee singular"), std::string::npos) << warning;
  t.foot[0].position = {0.0, 0.2107, -0.6};
  t.foot[1].position = {0.0, -0.2107, -0.804};
  expectError(t, IkLevel::velocity, "knee singular");
  // Ankle gimbal: foot rolled by π/2 relative to the shank.
  t.foot[1].position = {0.0, -0.2107, -0.6};
  t.foot[1].Q = core::Rx(M_PI / 2);
  expectError(t, IkLevel::velocity, "ankle gimbal");
}

}  // namespace
}  // namespace mechsim::test
