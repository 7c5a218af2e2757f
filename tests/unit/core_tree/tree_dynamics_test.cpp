// Core kinematic tree: RNEA, CRBA, point Jacobians and energy, checked against independent
// formulations (body-Jacobian mass matrix, finite differences of kinematics, power balance).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "mechsim/core/crba.hpp"
#include "mechsim/core/error.hpp"
#include "mechsim/core/rnea.hpp"
#include "mechsim/core/tree_energy.hpp"
#include "mechsim/core/tree_forward_dynamics.hpp"
#include "mechsim/core/tree_jacobian.hpp"
#include "mechsim/core/tree_kinematics.hpp"
#include "mechsim/test/finite_difference.hpp"
#include "random_tree.hpp"

namespace mechsim::test {
namespace {

using core::KinematicTree;
using core::TreeData;

// A smooth motion through (q0, v0, a0) at t = 0: angles and root position quadratic in t, root
// orientation exp(t ω0 + ½ t² α0) R0, whose angular velocity and acceleration at t = 0 are exactly
// ω0 and α0 (dexp(φ) = 1 + ½[φ] + …).
struct Motion {
  const KinematicTree& tree;
  Eigen::VectorXd q0, v0, a0;
  Eigen::VectorXd at(double t) const {
    Eigen::VectorXd q = q0;
    for (const auto& b : tree.bodies()) {
      if (b.joint == core::JointType::revolute)
        q[b.qIndex] = q0[b.qIndex] + t * v0[b.vIndex] + 0.5 * t * t * a0[b.vIndex];
      if (b.joint == core::JointType::freeFlyer) {
        const Eigen::Vector3d phi = t * v0.segment<3>(b.vIndex) + 0.5 * t * t * a0.segment<3>(b.vIndex);
        const Eigen::Quaterniond r0(q0[b.qIndex], q0[b.qIndex + 1], q0[b.qIndex + 2], q0[b.qIndex + 3]);
        const Eigen::Quaterniond r =
            phi.norm() > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(phi.norm(), phi.normalized())) * r0 : r0;
        q.segment<4>(b.qIndex) << r.w(), r.x(), r.y(), r.z();
        q.segment<3>(b.qIndex + 4) = q0.segment<3>(b.qIndex + 4) + t * v0.segment<3>(b.vIndex + 3) +
                                     0.5 * t * t * a0.segment<3>(b.vIndex + 3);
      }
    }
    return q;
  }
};

Eigen::Vector3d vee(const Eigen::Matrix3d& W) { return {W(2, 1), W(0, 2), W(1, 0)}; }

class TreeDynamics : public ::testing::TestWithParam<bool> {};

TEST_P(TreeDynamics, RneaEqualsMassMatrixTimesAccelerationPlusBias) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const KinematicTree tree = randomTree(rng, 12, GetParam());
    TreeData d(tree);
    const Eigen::VectorXd q = randomConfiguration(tree, rng);
    const Eigen::VectorXd v = Eigen::VectorXd::Random(tree.nv()), a = Eigen::VectorXd::Random(tree.nv());
    std::vector<core::Vector6d> fext(static_cast<std::size_t>(tree.bodyCount()));
    for (auto& f : fext) f = core::Vector6d::Random();
    const Eigen::VectorXd tau = rnea(tree, d, q, v, a, &fext);
    const Eigen::VectorXd h = nonLinearEffects(tree, d, q, v, &fext);
    const Eigen::MatrixXd M = crba(tree, d, q);
    // Both sides are O(10) sums of exact products: 1e-12 relative is round-off with margin.
    EXPECT_LT(relativeError(M * a + h, tau), 1e-12) << "trial " << trial;
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success) << "M must be positive definite";
  }
}

TEST_P(TreeDynamics, MassMatrixEqualsSumOfBodyJacobianInertias) {
  std::mt19937 rng(12);
  const KinematicTree tree = randomTree(rng, 15, GetParam());
  TreeData d(tree);
  const Eigen::VectorXd q = randomConfiguration(tree, rng);
  const Eigen::MatrixXd M = crba(tree, d, q);
  // Independent formulation on the world-frame kinematics: M = Σ_k J_ω,kᵀ I_Gk J_ω,k + m_k J_G,kᵀ J_G,k.
  core::forwardKinematics(tree, d, q);
  Eigen::MatrixXd ref = Eigen::MatrixXd::Zero(tree.nv(), tree.nv()), J;
  for (int k = 0; k < tree.bodyCount(); ++k) {
    const auto kk = static_cast<std::size_t>(k);
    core::pointJacobian(tree, d, k, d.com[kk], J);
    const Eigen::Matrix3d IG = d.R[kk] * tree.body(k).inertia.inertia * d.R[kk].transpose();
    ref += J.topRows(3).transpose() * IG * J.topRows(3) +
           tree.body(k).inertia.mass * J.bottomRows(3).transpose() * J.bottomRows(3);
  }
  EXPECT_LT((M - ref).cwiseAbs().maxCoeff(), 1e-12 * ref.cwiseAbs().maxCoeff());  // round-off
}

TEST_P(TreeDynamics, GravityTorquesAreJacobianTransposeOfWeights) {
  std::mt19937 rng(13);
  const KinematicTree tree = randomTree(rng, 10, GetParam());
  TreeData d(tree);
  const Eigen::VectorXd q = randomConfiguration(tree, rng);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(tree.nv());
  const Eigen::VectorXd g = rnea(tree, d, q, zero, zero);
  core::forwardKinematics(tree, d, q);
  Eigen::VectorXd ref = Eigen::VectorXd::Zero(tree.nv());
  Eigen::MatrixXd J;
  for (int k = 0; k < tree.bodyCount(); ++k) {
    core::pointJacobian(tree, d, k, d.com[static_cast<std::size_t>(k)], J);
    ref -= J.bottomRows(3).transpose() * (tree.body(k).inertia.mass * tree.gravity());
  }
  EXPECT_LT(relativeError(g, ref), 1e-12);  // round-off
}

TEST_P(TreeDynamics, PointJacobianAndAccelerationMatchFiniteDifferences) {
  std::mt19937 rng(14);
  const KinematicTree tree = randomTree(rng, 12, GetParam());
  TreeData d(tree);
  const Motion m{tree, randomConfiguration(tree, rng), Eigen::VectorXd::Random(tree.nv()),
                 Eigen::VectorXd::Random(tree.nv())};
  const int body = tree.bodyCount() - 1;
  const Eigen::Vector3d local(0.1, -0.2, 0.3);
  auto pose = [&](double t, Eigen::Matrix3d& R) {
    core::forwardKinematics(tree, d, m.at(t));
    R = d.R[static_cast<std::size_t>(body)];
    return Eigen::Vector3d(d.p[static_cast<std::size_t>(body)] + R * local);
  };
  const double h = 1e-4;
  Eigen::Matrix3d Rp, R0, Rm;
  const Eigen::Vector3d Pp = pose(h, Rp), P0 = pose(0.0, R0), Pm = pose(-h, Rm);
  const Eigen::Vector3d vFd = (Pp - Pm) / (2 * h), aFd = (Pp - 2 * P0 + Pm) / (h * h);
  const Eigen::Matrix3d Rd = (Rp - Rm) / (2 * h), Rdd = (Rp - 2 * R0 + Rm) / (h * h);
  const Eigen::Vector3d wFd = vee(Rd * R0.transpose());
  const Eigen::Vector3d alphaFd = vee((Rdd - core::skew(wFd) * Rd) * R0.transpose());

  core::forwardKinematics(tree, d, m.q0, m.v0, m.a0);
  Eigen::MatrixXd J;
  core::pointJacobian(tree, d, body, P0, J);
  const core::Vector6d Jv = J * m.v0;
  const core::Vector6d vel = core::pointVelocity(d, body, P0);
  const core::Vector6d acc = core::pointAcceleration(d, body, P0);
  // Central differences with h = 1e-4: truncation ~h²|x'''| ≈ 1e-7 for O(1) motions, round-off
  // for the second difference ~1e-16/h² = 1e-8; so 1e-6 absolute.
  EXPECT_LT((Jv.tail<3>() - vFd).norm(), 1e-6);
  EXPECT_LT((Jv.head<3>() - wFd).norm(), 1e-6);
  EXPECT_LT((vel - Jv).norm(), 1e-13);  // same quantity, two routes
  EXPECT_LT((acc.tail<3>() - aFd).norm(), 1e-5);  // second differences: ~1e-6 round-off + truncation
  EXPECT_LT((acc.head<3>() - alphaFd).norm(), 1e-5);
}

TEST_P(TreeDynamics, PowerBalanceAndKineticEnergy) {
  std::mt19937 rng(15);
  const KinematicTree tree = randomTree(rng, 12, GetParam());
  TreeData d(tree);
  const Motion m{tree, randomConfiguration(tree, rng), Eigen::VectorXd::Random(tree.nv()),
                 Eigen::VectorXd::Random(tree.nv())};
  // Total energy along the motion, with v(t) ≈ v0 + t a0 (exact to O(t²) for the derivative at 0).
  auto energy = [&](double t) {
    core::forwardKinematics(tree, d, m.at(t), Eigen::VectorXd(m.v0 + t * m.a0));
    Eigen::VectorXd e(1);
    e[0] = core::kineticEnergy(tree, d) + core::potentialEnergy(tree, d);
    return e;
  };
  // v(t) = v0 + t a0 is the true generalized velocity of m.at(t) only to first order for the
  // free-flyer angular part (dexp), which enters dE/dt at t = 0 only at O(t): exact at t = 0.
  const double dEdt = centralDifference(energy, 0.0, 1e-5)[0];
  const Eigen::VectorXd tau = rnea(tree, d, m.q0, m.v0, m.a0);
  // Central difference h = 1e-5 on O(10) J energies: truncation ~1e-9, round-off ~1e-10.
  EXPECT_NEAR(dEdt, m.v0.dot(tau), 1e-7 * std::max(1.0, std::abs(dEdt)));
  const Eigen::MatrixXd M = crba(tree, d, m.q0);
  core::forwardKinematics(tree, d, m.q0, m.v0);
  EXPECT_NEAR(core::kineticEnergy(tree, d), 0.5 * m.v0.dot(M * m.v0), 1e-12 * m.v0.dot(M * m.v0));
}

TEST_P(TreeDynamics, ForwardDynamicsInvertsRnea) {
  std::mt19937 rng(16);
  const KinematicTree tree = randomTree(rng, 12, GetParam());
  TreeData d(tree);
  core::ForwardDynamicsWorkspace work(tree);
  const Eigen::VectorXd q = randomConfiguration(tree, rng), v = Eigen::VectorXd::Random(tree.nv());
  const Eigen::VectorXd a = Eigen::VectorXd::Random(tree.nv());
  const Eigen::VectorXd tau = rnea(tree, d, q, v, a);
  Eigen::VectorXd aBack;
  core::forwardDynamics(tree, d, work, q, v, tau, aBack);
  // Cholesky of a well-conditioned 18×18 M: 1e-9 leaves room for its condition number (~1e3).
  EXPECT_LT((aBack - a).cwiseAbs().maxCoeff(), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(FixedAndFloating, TreeDynamics, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "floating" : "fixed"; });

TEST(TreeDynamics, FreeFlightConservesMomentumWithoutGravity) {
  // With g = 0, τ = 0 and no loads, the root wrench RNEA returns is the rate of change of the
  // centroidal momentum, so forward dynamics with zero torques must leave momentum constant:
  // check dP/dt and dL/dt at one instant by a finite difference along the computed motion.
  std::mt19937 rng(17);
  const KinematicTree tree = randomTree(rng, 10, true, Eigen::Vector3d::Zero());
  TreeData d(tree);
  core::ForwardDynamicsWorkspace work(tree);
  const Eigen::VectorXd q = randomConfiguration(tree, rng), v = Eigen::VectorXd::Random(tree.nv());
  Eigen::VectorXd a;
  core::forwardDynamics(tree, d, work, q, v, Eigen::VectorXd::Zero(tree.nv()), a);
  const Motion m{tree, q, v, a};
  auto momentum = [&](double t) {
    core::forwardKinematics(tree, d, m.at(t), Eigen::VectorXd(v + t * a));
    return Eigen::VectorXd(core::centroidalMomentum(tree, d));
  };
  // The motion's velocity matches v + t a only to first order (dexp), enough for d/dt at 0;
  // central difference h = 1e-5 on O(1) momenta: truncation + round-off ~1e-9.
  EXPECT_LT(centralDifference(momentum, 0.0, 1e-5).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(KinematicTree, RejectsInvalidBodiesNamingThem) {
  core::KinematicTree tree;
  core::TreeBody b;
  b.name = "thigh";
  b.inertia.mass = -1.0;
  try {
    tree.addBody(b);
    FAIL() << "negative mass accepted";
  } catch (const core::InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("'thigh'"), std::string::npos) << e.what();
  }
  b.inertia.mass = 1.0;
  b.inertia.inertia = Eigen::Vector3d(1.0, 1.0, 3.0).asDiagonal();  // violates I1 + I2 >= I3
  EXPECT_THROW(tree.addBody(b), core::InvalidInputError);
  b.inertia.inertia = Eigen::Vector3d(1.0, 1.0, 1.0).asDiagonal();
  b.axis = Eigen::Vector3d(1.0, 1.0, 0.0);
  EXPECT_THROW(tree.addBody(b), core::InvalidInputError);
  b.axis = Eigen::Vector3d::UnitX();
  b.parent = 3;
  EXPECT_THROW(tree.addBody(b), core::InvalidInputError);
  b.parent = -1;
  EXPECT_EQ(tree.addBody(b), 0);
  b.name = "free";
  b.parent = 0;
  b.joint = core::JointType::freeFlyer;
  EXPECT_THROW(tree.addBody(b), core::InvalidInputError);
}

}  // namespace
}  // namespace mechsim::test
