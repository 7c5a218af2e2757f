// Humanoid inverse dynamics: NOC vs RNEA (V17), Tᵀ w^C = 0 (V16), thesis Ṫ (V18), I = TᵀMT vs CRBA
// (V14), energy/skew property (V15), thesis-mode results (V20, V24, V25) and physical mode (V22).
#include <gtest/gtest.h>

#include "gait_run.hpp"
#include "humanoid_test_util.hpp"
#include "mechsim/core/crba.hpp"
#include "mechsim/core/rnea.hpp"
#include "mechsim/core/tree_energy.hpp"
#include "mechsim/humanoid/gait.hpp"
#include "mechsim/humanoid/inverse_dynamics.hpp"
#include "mechsim/test/finite_difference.hpp"

namespace mechsim::test {
namespace {

using namespace humanoid;

struct State {
  Eigen::VectorXd q, v, a;
};

State randomState(std::mt19937& rng) {
  State s{randomHumanoidState(rng), Eigen::VectorXd::Random(kNv), Eigen::VectorXd::Random(kNv)};
  return s;
}

TEST(HumanoidNoc, AgreesWithRneaIn3DWithFootWrench) {
  const HumanoidModel model;
  NocDynamics noc(model);
  core::TreeData d(model.tree());
  std::mt19937 rng(21);
  for (int trial = 0; trial < 50; ++trial) {
    const State s = randomState(rng);
    noc.update(s.q, s.v);
    // A random external wrench on the left toes (moment about its CoM; force).
    Eigen::VectorXd wE = Eigen::VectorXd::Zero(6 * kBodyCount);
    const int toes = model.leg(Side::left).toes;
    wE.segment<6>(6 * toes) = Eigen::Matrix<double, 6, 1>::Random() * 50.0;
    const Eigen::VectorXd b = noc.b(s.a, wE);
    std::vector<core::Vector6d> fext(kBodyCount, core::Vector6d::Zero());
    fext[static_cast<std::size_t>(toes)] = core::spatialForceAt(noc.data().com[static_cast<std::size_t>(toes)],
                                                                wE.segment<3>(6 * toes), wE.segment<3>(6 * toes + 3));
    const Eigen::VectorXd tau = core::rnea(model.tree(), d, s.q, s.v, s.a, &fext);
    // Two formulations summing O(100) N·m terms: required 1e-9 relative; round-off is ~1e-13.
    EXPECT_LT(relativeError(b, tau), 1e-9) << trial;
    // V14: I = TᵀMT equals the CRBA mass matrix (and is therefore SPD).
    EXPECT_LT((noc.generalizedInertia() - core::crba(model.tree(), d, s.q)).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(HumanoidNoc, ConstraintWrenchesDoNoWork) {
  // V16: joint reactions (force F_j at p_j, moment ⟂ a_j, on the child, opposite on the parent)
  // stacked about each CoM are annihilated by Tᵀ; an axial moment gives a_j·M_j in row j.
  const HumanoidModel model;
  NocDynamics noc(model);
  std::mt19937 rng(22);
  const State s = randomState(rng);
  noc.update(s.q, s.v);
  const core::TreeData& d = noc.data();
  for (bool axial : {false, true}) {
    Eigen::VectorXd wC = Eigen::VectorXd::Zero(6 * kBodyCount), expected = Eigen::VectorXd::Zero(kNv);
    for (int k = 1; k < kBodyCount; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const int parent = model.tree().body(k).parent;
      const Eigen::Vector3d a = d.S[kk].col(0).head<3>(), pj = d.p[kk];
      const Eigen::Vector3d F = Eigen::Vector3d::Random() * 100.0;
      Eigen::Vector3d M = Eigen::Vector3d::Random() * 10.0;
      M -= a.dot(M) * a;
      if (axial) {
        M += 3.0 * a;
        expected[model.tree().body(k).vIndex] = 3.0;
      }
      auto add = [&](int body, double sign) {
        const Eigen::Vector3d G = d.com[static_cast<std::size_t>(body)];
        wC.segment<3>(6 * body) += sign * (M + (pj - G).cross(F));
        wC.segment<3>(6 * body + 3) += sign * F;
      };
      add(k, 1.0);
      add(parent, -1.0);
    }
    // Sums of O(100) terms: 1e-10 absolute is round-off.
    EXPECT_LT((noc.T().transpose() * wC - expected).cwiseAbs().maxCoeff(), 1e-10) << "axial " << axial;
  }
}

TEST(HumanoidNoc, TdotMatchesFiniteDifferenceAndThesisFormOnlyInPlane) {
  const HumanoidModel model;
  NocDynamics noc(model), noc2(model);
  std::mt19937 rng(23);
  const State s = randomState(rng);
  auto Tat = [&](double t) {
    // q(t) along ν with a constant-ω pelvis rotation (exact first derivative at t = 0).
    Eigen::VectorXd q = s.q;
    const Eigen::Vector3d phi = t * s.v.head<3>();
    const Eigen::Quaterniond r0(s.q[0], s.q[1], s.q[2], s.q[3]);
    const Eigen::Quaterniond r = Eigen::Quaterniond(Eigen::AngleAxisd(phi.norm(), phi.normalized())) * r0;
    q.head<4>() << r.w(), r.x(), r.y(), r.z();
    q.segment<3>(4) += t * s.v.segment<3>(3);
    q.tail<kJoints>() += t * s.v.tail<kJoints>();
    noc2.update(q, s.v);
    return Eigen::Map<const Eigen::VectorXd>(noc2.T().data(), noc2.T().size()).eval();
  };
  noc.update(s.q, s.v);
  const Eigen::VectorXd fd = centralDifference(Tat, 0.0, 1e-6);
  // humanoid.md V13: 1e-7 (central difference, h = 1e-6).
  EXPECT_LT((fd - Eigen::Map<const Eigen::VectorXd>(noc.Tdot().data(), noc.Tdot().size())).cwiseAbs().maxCoeff(), 1e-7);

  // V18: the thesis Ṫ (axis derivatives dropped) gives the same b on the planar gait, not in 3D.
  const Eigen::VectorXd wE = Eigen::VectorXd::Zero(6 * kBodyCount);
  noc2.update(s.q, s.v, true);
  const double diff3d = (noc2.b(s.a, wE) - noc.b(s.a, wE)).cwiseAbs().maxCoeff();
  EXPECT_GT(diff3d, 1e-2) << "the thesis Ṫ must differ in 3D";
  LegIk ik(model);
  const Gait gait{GaitParameters{}};
  for (double t : {0.1, 0.3, 0.7}) {
    const GaitSample g = gait.sample(t);
    const IkTarget target = g.ikTarget();
    Eigen::VectorXd q, v, a;
    ik.solve(target, IkLevel::acceleration, q, v, a);
    noc.update(q, v);
    noc2.update(q, v, true);
    // Planar motion: every ȧ_j is ω_parent × a_j with both along y, so exactly zero.
    EXPECT_LT((noc2.b(a, wE) - noc.b(a, wE)).cwiseAbs().maxCoeff(), 1e-12) << t;
  }
}

TEST(HumanoidNoc, KineticEnergyRateEqualsPowerWithoutGravity) {
  // V15 with g = 0: dE_kin/dt = νᵀ b along ν(t) = ν + t ν̇ (b has no gravity).
  HumanoidParameters p = HumanoidParameters::defaults();
  p.gravity = 0.0;
  const HumanoidModel model(p);
  NocDynamics noc(model);
  core::TreeData d(model.tree());
  std::mt19937 rng(24);
  const State s = randomState(rng);
  auto energy = [&](double t) {
    Eigen::VectorXd q = s.q;
    const Eigen::Vector3d phi = t * s.v.head<3>() + 0.5 * t * t * s.a.head<3>();
    const Eigen::Quaterniond r0(s.q[0], s.q[1], s.q[2], s.q[3]);
    const Eigen::Quaterniond r = Eigen::Quaterniond(Eigen::AngleAxisd(phi.norm(), phi.normalized())) * r0;
    q.head<4>() << r.w(), r.x(), r.y(), r.z();
    q.segment<3>(4) += t * s.v.segment<3>(3) + 0.5 * t * t * s.a.segment<3>(3);
    q.tail<kJoints>() += t * s.v.tail<kJoints>() + 0.5 * t * t * s.a.tail<kJoints>();
    core::forwardKinematics(model.tree(), d, q, Eigen::VectorXd(s.v + t * s.a));
    return Eigen::VectorXd::Constant(1, core::kineticEnergy(model.tree(), d));
  };
  noc.update(s.q, s.v);
  const double power = s.v.dot(noc.b(s.a, Eigen::VectorXd::Zero(6 * kBodyCount)));
  // Central difference h = 1e-5 on O(100) J: truncation + round-off ~1e-8 relative.
  EXPECT_NEAR(centralDifference(energy, 0.0, 1e-5)[0], power, 1e-7 * std::max(1.0, std::abs(power)));
}

TEST(HumanoidThesisMode, FrontalTorquesZeroAndStanceAnkleConstantAndEqual) {
  const HumanoidModel model(HumanoidParameters::thesisSet());
  for (GaitDatum datum : {GaitDatum::A1, GaitDatum::A2}) {
    GaitParameters gp;
    gp.datum = datum;
    const GaitRun run = runGait(model, gp);
    double stanceAnkle[2] = {NAN, NAN};
    for (std::size_t i = 0; i < run.t.size(); ++i) {
      const auto& tau = run.r[i].tau;  // joint j has ν index 6 + j
      for (int leg = 0; leg < 2; ++leg) {
        // V24 (hip_roll, ankle_roll, ankle_yaw): planar motion, planar loads; 1e-9 N·m (spec).
        EXPECT_LT(std::abs(tau[7 * leg + 1]) + std::abs(tau[7 * leg + 4]) + std::abs(tau[7 * leg + 5]), 1e-9);
        if (run.g[i].stance[leg]) {
          // V25: the stance foot does not move, so its ankle pitch carries only the 1 N force moment.
          if (std::isnan(stanceAnkle[leg])) stanceAnkle[leg] = tau[7 * leg + 3];
          EXPECT_NEAR(tau[7 * leg + 3], stanceAnkle[leg], 1e-9) << run.t[i];
        }
      }
    }
    EXPECT_NEAR(stanceAnkle[0], stanceAnkle[1], 1e-12);
    EXPECT_GT(std::abs(stanceAnkle[0]), 1e-3);  // not trivially zero: 1 N at 0.256 m ≈ 0.26 N·m
  }
}

TEST(HumanoidThesisMode, LegTorquesIndependentOfUpperBodyMasses) {
  HumanoidParameters heavy = HumanoidParameters::thesisSet();
  for (const char* key : {"body.pelvis.mass", "body.torso_lower.mass", "body.torso_upper.mass",
                          "body.left.upper_arm.mass", "body.left.forearm.mass"})
    heavy.set(key, 20.0);
  const HumanoidModel a(HumanoidParameters::thesisSet()), b(heavy);
  const GaitRun ra = runGait(a, GaitParameters{}, 0.05), rb = runGait(b, GaitParameters{}, 0.05);
  for (std::size_t i = 0; i < ra.t.size(); ++i)  // V20: 1e-12 relative (round-off)
    EXPECT_LT(relativeError(rb.r[i].tau.head<14>(), ra.r[i].tau.head<14>()), 1e-12) << ra.t[i];
}

TEST(HumanoidPhysicalMode, GroundWrenchBalancesTheBaseRows) {
  const HumanoidModel model;
  const GaitRun run = runGait(model, GaitParameters{}, 0.05);
  core::TreeData d(model.tree());
  LegIk ik(model);
  const Gait gait{GaitParameters{}};
  for (std::size_t i = 0; i < run.t.size(); ++i) {
    const InverseDynamicsResult& r = run.r[i];
    EXPECT_LT(r.baseResidual.cwiseAbs().maxCoeff(), 1e-10);  // V22
    // f = Σ m_k a_Gk − M g_vec, with a_Gk from the forward recursion (independent of b).
    const GaitSample g = gait.sample(run.t[i]);
    const IkTarget target = g.ikTarget();
    Eigen::VectorXd q, v, a;
    ik.solve(target, IkLevel::acceleration, q, v, a);
    core::forwardKinematics(model.tree(), d, q, v, a);
    Eigen::Vector3d f = -model.tree().totalMass() * model.tree().gravity();
    for (int k = 0; k < kBodyCount; ++k)
      f += model.tree().body(k).inertia.mass * core::pointAcceleration(d, k, d.com[static_cast<std::size_t>(k)]).tail<3>();
    const int st = g.stance[0] ? 0 : 1;
    EXPECT_LT((r.foot[st].force - f).norm(), 1e-9 * f.norm());  // round-off of O(600) N sums
    EXPECT_TRUE(r.foot[st].normalPositive);
    // humanoid.md §10.4: the planar gait puts the CoP on the inner side of the stance foot, ~0.2 m.
    const double inward = -sideSign(st == 0 ? Side::left : Side::right) * (r.foot[st].cop.y() - g.ankle[st].position.y());
    EXPECT_GT(inward, 0.1) << run.t[i];
    EXPECT_FALSE(r.foot[st].copInsideSole);
  }
}

}  // namespace
}  // namespace mechsim::test
