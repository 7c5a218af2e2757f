// Thesis data: printed platform transform and its derivatives (2.2.9, 2.3.3 with E9, a_P terms),
// App. A.1 chain-1 entries, Table 2.6.1, rrrur3.md §3.4 placement and the thesis §2.5 trajectory (V3, V4,
// V27–V29).
#include <gtest/gtest.h>

#include "mechsim/rrrur3/thesis_trajectory.hpp"
#include "mechsim/test/finite_difference.hpp"
#include "rrrur3_test_util.hpp"

namespace mechsim::rrrur3 {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(Rrrur3ThesisData, V3_PlatformTransformAndDerivativesMatchPrintedTerms) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  for (int n = 0; n < test::kRandomSamples; ++n) {
    const double f = u(rng), t = u(rng), p = u(rng);        // φ, θ, ψ
    const double df = u(rng), dt = u(rng), dp = u(rng);     // rates
    const double ddf = u(rng), ddt = u(rng), ddp = u(rng);  // accelerations
    const double cf = std::cos(f), sf = std::sin(f), ct = std::cos(t), st = std::sin(t), cp = std::cos(p), sp = std::sin(p);
    Eigen::Matrix3d tP;  // (2.2.9)
    tP << ct * cp * cf - sp * sf, -ct * sp * cf - cp * sf, st * cf,  //
        ct * cp * sf + sp * cf, cp * cf - ct * sp * sf, st * sf,     //
        st * (-cp), st * sp, ct;
    Eigen::Matrix3d vP;  // (2.3.3), vP11 and vP22 as corrected by E9
    vP << cp * sf * (-dp - df * ct) - cf * (dt * st * cp + sp * (dp * ct + df)),
        sp * sf * (dp + df * ct) - cf * (cp * (dp * ct + df) - dt * st * sp), dt * ct * cf - df * st * sf,
        cp * cf * (dp + df * ct) - sf * (dt * st * cp + sp * (dp * ct + df)),
        cp * sf * (-dp * ct - df) - sp * (cf * (dp + df * ct) - dt * st * sf), dt * ct * sf + df * st * cf,
        dp * st * sp - dt * ct * cp, dt * ct * sp + dp * st * cp, -dt * st;
    Eigen::Matrix3d aP;  // thesis §2.4, as printed
    aP(0, 0) = cp * cf * (-ddt * st - dt * dt * ct) + ct * cf * (-ddp * sp - dp * dp * cp) - sf * (ddp * cp - dp * dp * sp) +
               ct * cp * (-ddf * sf - df * df * cf) + sp * (df * df * sf - ddf * cf) + 2 * dt * dp * st * sp * cf +
               2 * dt * df * st * cp * sf + 2 * dp * df * ct * sp * sf - 2 * dp * df * cp * cf;
    aP(0, 1) = -sp * cf * (-ddt * st - dt * dt * ct) + ct * cf * (dp * dp * sp - ddp * cp) - sf * (-ddp * sp - dp * dp * cp) -
               ct * sp * (-ddf * sf - df * df * cf) + cp * (df * df * sf - ddf * cf) + 2 * dt * dp * st * cp * cf -
               2 * dt * df * st * sp * sf + 2 * dp * df * ct * cp * sf + 2 * dp * df * sp * cf;
    aP(0, 2) = cf * (ddt * ct - dt * dt * st) + st * (-ddf * sf - df * df * cf) - 2 * dt * df * ct * sf;
    aP(1, 0) = cp * sf * (-ddt * st - dt * dt * ct) + ct * sf * (-ddp * sp - dp * dp * cp) + cf * (ddp * cp - dp * dp * sp) +
               ct * cp * (ddf * cf - df * df * sf) + sp * (-ddf * sf - df * df * cf) + 2 * dt * dp * st * sp * sf -
               2 * dt * df * st * cp * cf - 2 * dp * df * ct * sp * cf - 2 * dp * df * cp * sf;
    aP(1, 1) = -sp * sf * (-ddt * st - dt * dt * ct) + ct * sf * (dp * dp * sp - ddp * cp) + cf * (-ddp * sp - dp * dp * cp) -
               ct * sp * (ddf * cf - df * df * sf) + cp * (-ddf * sf - df * df * cf) + 2 * dt * dp * st * cp * sf +
               2 * dt * df * st * sp * cf - 2 * dp * df * ct * cp * cf + 2 * dp * df * sp * sf;
    aP(1, 2) = sf * (ddt * ct - dt * dt * st) + st * (ddf * cf - df * df * sf) + 2 * dt * df * ct * cf;
    aP(2, 0) = cp * (dt * dt * st - ddt * ct) - st * (-ddp * sp - dp * dp * cp) + 2 * dt * dp * ct * sp;
    aP(2, 1) = -sp * (dt * dt * st - ddt * ct) - st * (dp * dp * sp - ddp * cp) + 2 * dt * dp * ct * cp;
    aP(2, 2) = -ddt * st - dt * dt * ct;
    Vector6d task, rates, accelerations;
    task << 0.01, 0.02, 0.03, f, t, p;
    rates << 0, 0, 0, df, dt, dp;
    accelerations << 0, 0, 0, ddf, ddt, ddp;
    const PlatformMotion m = motionFromTask(task, rates, accelerations);
    const Eigen::Matrix3d W = core::skew(m.omega);
    // Closed-form trigonometric expressions of O(π²) size: round-off ~1e-14 (rrrur3.md V3: 1e-12).
    EXPECT_LT((m.pose.R - tP).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((W * m.pose.R - vP).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT(((core::skew(m.alpha) + W * W) * m.pose.R - aP).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(Rrrur3ThesisData, V4_ChainOneTransformMatchesAppendixA1) {
  Parameters p = Parameters::thesis();
  p.set("chain1.h1514", 57.75e-3);  // App. A's value (E14), this test only
  std::mt19937 rng(32);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  for (int n = 0; n < test::kRandomSamples; ++n) {
    const double b1615 = u(rng), b1716 = u(rng);
    p.set("chain1.beta1615", b1615);
    p.set("chain1.beta1716", b1716);
    const Model model(p);
    const Vector6d q = test::randomChainQ(rng);
    const double t54 = q[0], t76 = q[1], t98 = q[2], t1110 = q[3], t1211 = q[4], t1413 = q[5];
    const double B = b1615 + t1211 + t1413;
    using std::cos;
    using std::sin;
    const double t11 = cos(b1716) * (-0.25 * cos(B - t1110 - t54 - t76 - t98) + 0.25 * cos(B - t1110 + t54 - t76 - t98) -
                                     0.25 * cos(B + t1110 - t54 + t76 + t98) + 0.25 * cos(B + t1110 + t54 + t76 + t98) +
                                     0.5 * cos(B - t54) + 0.5 * cos(B + t54)) +
                       sin(b1716) * (0.5 * cos(t1110 + t54 + t76 + t98) - 0.5 * cos(t1110 - t54 + t76 + t98));
    const double t12 = 0.25 * sin(B - t1110 - t54 - t76 - t98) - 0.25 * sin(B - t1110 + t54 - t76 - t98) +
                       0.25 * sin(B + t1110 - t54 + t76 + t98) - 0.25 * sin(B + t1110 + t54 + t76 + t98) -
                       0.5 * sin(B - t54) - 0.5 * sin(B + t54);
    const double t13 = sin(b1716) * (-0.25 * cos(B - t1110 - t54 - t76 - t98) + 0.25 * cos(B - t1110 + t54 - t76 - t98) -
                                     0.25 * cos(B + t1110 - t54 + t76 + t98) + 0.25 * cos(B + t1110 + t54 + t76 + t98) +
                                     0.5 * cos(B - t54) + 0.5 * cos(B + t54)) +
                       cos(b1716) * (0.5 * cos(t1110 - t54 + t76 + t98) - 0.5 * cos(t1110 + t54 + t76 + t98));
    const double t14 = sin(t54) * ((-57.75 * cos(t1211 + t1413) - 100 * cos(t1211)) * cos(t1110 + t76 + t98) -
                                   150 * cos(t76 + t98) - 150 * cos(t76) - 50) +
                       cos(t54) * (-57.75 * sin(t1211 + t1413) - 100 * sin(t1211));
    const ChainFrames f = chainFrames(model.chain[0], q);
    // Sums of ten O(1) cosines: round-off ~1e-15; t14 in mm of O(500 mm): ~1e-12 mm.
    EXPECT_NEAR(f.R17(0, 0), t11, 1e-13);
    EXPECT_NEAR(f.R17(0, 1), t12, 1e-13);
    EXPECT_NEAR(f.R17(0, 2), t13, 1e-13);
    EXPECT_NEAR(f.P.x() * 1e3, t14, 1e-10);
  }
}

TEST(Rrrur3ThesisData, V27_ParametersEqualTable261InSi) {
  const Parameters p = Parameters::thesis();
  const double beta10[3] = {0, 120, 240}, beta1615[3] = {180, 300, 60};
  for (int i = 0; i < kChains; ++i) {
    const ChainParameters& c = p.chain[i];
    EXPECT_DOUBLE_EQ(c.beta10, beta10[i] * kDeg);
    EXPECT_DOUBLE_EQ(c.beta1615, beta1615[i] * kDeg);
    EXPECT_DOUBLE_EQ(c.beta32, 90 * kDeg);
    EXPECT_DOUBLE_EQ(c.beta1716, 180 * kDeg);
    EXPECT_DOUBLE_EQ(c.h21, 0.195);
    EXPECT_DOUBLE_EQ(c.h43, 0.0375);
    EXPECT_DOUBLE_EQ(c.h65, 0.050);
    EXPECT_DOUBLE_EQ(c.h87, 0.150);
    EXPECT_DOUBLE_EQ(c.h109, 0.150);
    EXPECT_DOUBLE_EQ(c.h1312, 0.100);
    EXPECT_DOUBLE_EQ(c.h1514, 0.057735);
    EXPECT_DOUBLE_EQ(c.mass[0], 0.0402);
    EXPECT_DOUBLE_EQ(c.mass[1], 0.0781);
    EXPECT_DOUBLE_EQ(c.mass[2], 0.0943);
    EXPECT_DOUBLE_EQ(c.mass[3], 0.0622);
    EXPECT_TRUE(c.r57.isApprox(Eigen::Vector3d(0, 0.050, 0.010)));
    EXPECT_TRUE(c.cog[0].isApprox(Eigen::Vector3d(0, 0.028, 0.0091)));
    EXPECT_TRUE(c.cog[1].isApprox(Eigen::Vector3d(0, 0.0832, 0)));
    EXPECT_TRUE(c.cog[2].isApprox(Eigen::Vector3d(0, 0.0962, 0)));
    EXPECT_TRUE(c.cog[3].isApprox(Eigen::Vector3d(0, 0.0576, 0)));
  }
  EXPECT_DOUBLE_EQ(p.platformMass, 0.0402);
  EXPECT_TRUE(p.platformCog.isApprox(Eigen::Vector3d(0, 0.028, 0.0091)));
  EXPECT_DOUBLE_EQ(p.gravity, 9.81);
  const Vector6d fe = thesisExternalLoad();
  EXPECT_EQ(fe, (Vector6d() << 0, 0, 2, 0, 0, 0.5).finished());
  // Inertias of rrrur3.md §4.2 (table values printed to 5 digits).
  const Model model(p);
  const double table[5][3] = {{8.6263e-6, 5.0250e-7, 8.6263e-6}, {1.4693e-4, 9.7625e-7, 1.4693e-4},
                              {1.7740e-4, 1.1787e-6, 1.7740e-4}, {5.2222e-5, 7.7750e-7, 5.2222e-5},
                              {1.6750e-5, 1.6750e-5, 3.3500e-5}};
  for (int b = 0; b < 5; ++b) {
    const Eigen::Matrix3d I = b < 4 ? model.chain[0].links[b].inertia : model.platform.inertia;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(I(k, k), table[b][k], 5e-5 * table[b][k]) << "body " << b + 1;
  }
  // Set by name, one chain or all.
  Parameters q = p;
  q.set("chain2.h87", 0.16);
  EXPECT_EQ(q.chain[1].h87, 0.16);
  EXPECT_EQ(q.chain[0].h87, 0.15);
  q.set("h109", 0.14);
  for (int i = 0; i < kChains; ++i) EXPECT_EQ(q.chain[i].h109, 0.14);
  EXPECT_EQ(q.get("chain3.h109"), 0.14);
  q.set("yG5", 0.0);
  EXPECT_EQ(q.platformCog.y(), 0.0);
  EXPECT_THROW(q.set("h99", 1.0), core::InvalidInputError);
  EXPECT_THROW(q.set("h65", NAN), core::InvalidInputError);
  q.set("h65", -1.0);
  EXPECT_THROW(Model{q}, core::InvalidInputError);
  for (const std::string& name : Parameters::names()) EXPECT_NO_THROW(p.get(name)) << name;
}

TEST(Rrrur3ThesisData, V28_ChainPlacementOfSection34) {
  const Model model(Parameters::thesis());
  const Eigen::Vector3d O4[3] = {{0, 195, 37.5}, {-168.875, -97.5, 37.5}, {168.875, -97.5, 37.5}};
  const Eigen::Vector3d r[3] = {{0, 57.735, 0}, {-49.99998, -28.8675, 0}, {49.99998, -28.8675, 0}};
  for (int i = 0; i < kChains; ++i) {
    // rrrur3.md §3.4 prints 3 decimals for O4 (168.875 for 195·cos 30° = 168.8749...) and 5 for r_i.
    EXPECT_LT((model.chain[i].O4 * 1e3 - O4[i]).cwiseAbs().maxCoeff(), 1e-3) << i;
    EXPECT_LT((model.chain[i].r * 1e3 - r[i]).cwiseAbs().maxCoeff(), 1e-5) << i;
    // k14 = (0, 0, −1) in frame 17 for every chain.
    EXPECT_LT((model.chain[i].R17in14.transpose().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);
  }
  // Equilateral triangle of side √3·h1514 ≈ 100 mm.
  EXPECT_NEAR((model.chain[1].r - model.chain[0].r).norm(), std::sqrt(3.0) * 0.057735, 1e-15);
  EXPECT_NEAR((model.chain[2].r - model.chain[1].r).norm(), std::sqrt(3.0) * 0.057735, 1e-15);
}

TEST(Rrrur3ThesisData, V29_ThesisTrajectory) {
  const core::QuinticPoseTrajectory path = thesisTrajectory();
  const Vector6d start = thesisStartPose(), end = thesisEndPose();
  EXPECT_EQ(path.at(0.0).position, start);
  EXPECT_LT((path.at(kThesisDuration).position - end).cwiseAbs().maxCoeff(), 1e-15);
  for (double t : {0.0, kThesisDuration, -1.0, 7.0}) {
    EXPECT_EQ(path.at(t).velocity, Vector6d::Zero());
    EXPECT_EQ(path.at(t).acceleration, Vector6d::Zero());
  }
  const core::PoseTrajectoryPoint mid = path.at(kThesisDuration / 2);
  EXPECT_LT((mid.position - 0.5 * (start + end)).cwiseAbs().maxCoeff(), 1e-15);  // s = ½ and β = (β_i + β_f)/2
  EXPECT_LT(mid.acceleration.cwiseAbs().maxCoeff(), 1e-15);                       // s̈(t_f/2) = 0
  // (ψ, θ, φ) read from anguloI/anguloF = (15, 25, 0)° → (25, −15, 0)° (E31); p in mm.
  EXPECT_NEAR(start[5], 15 * kDeg, 1e-16);
  EXPECT_NEAR(start[4], 25 * kDeg, 1e-16);
  EXPECT_NEAR(end[4], -15 * kDeg, 1e-16);
  EXPECT_EQ(start[3], 0.0);
  for (double t = 0.05; t < kThesisDuration; t += 0.1) {
    const auto x = [&](double s) { return Eigen::VectorXd(path.at(s).position); };
    const auto v = [&](double s) { return Eigen::VectorXd(path.at(s).velocity); };
    // h = 1e-5 s on a quintic of O(0.3) amplitude: truncation ~h² = 1e-10 of the rates.
    EXPECT_LT((mechsim::test::centralDifference(x, t, 1e-5) - path.at(t).velocity).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((mechsim::test::centralDifference(v, t, 1e-5) - path.at(t).acceleration).cwiseAbs().maxCoeff(), 1e-9);
  }
}

}  // namespace
}  // namespace mechsim::rrrur3
