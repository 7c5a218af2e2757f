// The body-frame RNEA and CRBA against the world-frame implementation they replaced (its numbers on
// the reference chain), and the articulated-body algorithm against CRBA + Cholesky (random trees
// with free-flyer roots, fixed joints, massless bodies and external forces) and against the
// closed-form dynamics of a planar double pendulum.
#include <gtest/gtest.h>

#include <cmath>

#include "mechsim/core/aba.hpp"
#include "mechsim/core/crba.hpp"
#include "mechsim/core/rnea.hpp"
#include "mechsim/core/tree_forward_dynamics.hpp"
#include "mechsim/test/finite_difference.hpp"
#include "random_tree.hpp"
#include "reference_chain.hpp"
#include "reference_chain_values.hpp"

namespace mechsim::test {
namespace {

Eigen::VectorXd values(const double (&x)[30]) { return Eigen::Map<const Eigen::VectorXd>(x, 30); }

TEST(BodyFrameAlgorithms, ReferenceChainMatchesTheWorldFrameImplementation) {
  const core::KinematicTree tree = referenceChain();
  core::TreeData d(tree);
  const ReferenceChainState s = referenceChainState();
  // Same sums in another order (body instead of world coordinates): round-off of O(100) terms of
  // size up to 2e3, so 1e-12 relative to the largest entry.
  EXPECT_LT(relativeError(core::rnea(tree, d, s.q, s.v, s.a), values(reference_values::tau)), 1e-12);
  const Eigen::MatrixXd M = core::crba(tree, d, s.q);
  EXPECT_LT(relativeError(M.diagonal(), values(reference_values::massDiagonal)), 1e-12);
  EXPECT_LT(relativeError(M.col(0), values(reference_values::massColumn0)), 1e-12);
  EXPECT_EQ(M, M.transpose());
  // M has condition number 3e6 here: the stored Cholesky solution of M q̈ = −h is itself 3.9e-12
  // (relative to max |q̈|) from its iteratively refined value, ABA's 4.5e-15 (measured), so ABA
  // agrees with it to 1e-11; its own accuracy shows in the residual: RNEA of the result must give
  // τ = 0 to round-off of the O(500) N·m torques (measured 1.1e-13; Cholesky's 8.6e-12).
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(tree.nv());
  const Eigen::VectorXd a = core::aba(tree, d, s.q, s.v, zero);
  EXPECT_LT(relativeError(a, values(reference_values::freeFallAcceleration)), 1e-11);
  EXPECT_LT(core::rnea(tree, d, s.q, s.v, a).cwiseAbs().maxCoeff(), 1e-12 * 500.0);
}

class Aba : public ::testing::TestWithParam<bool> {};

TEST_P(Aba, EqualsCrbaCholeskyWithExternalForces) {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 20; ++trial) {
    const core::KinematicTree tree = randomTree(rng, 12, GetParam());
    core::TreeData d(tree);
    core::ForwardDynamicsWorkspace work(tree);
    const Eigen::VectorXd q = randomConfiguration(tree, rng);
    const Eigen::VectorXd v = Eigen::VectorXd::Random(tree.nv()), tau = 10.0 * Eigen::VectorXd::Random(tree.nv());
    std::vector<core::Vector6d> fext(static_cast<std::size_t>(tree.bodyCount()));
    for (auto& f : fext) f = core::Vector6d::Random();
    Eigen::VectorXd ref;
    core::forwardDynamics(tree, d, work, q, v, tau, ref, &fext);
    // Two O(n) / O(n³) solutions of a well-conditioned 18×18 system (cond ≲ 1e4): 1e-12 relative.
    EXPECT_LT(relativeError(core::aba(tree, d, q, v, tau, &fext), ref), 1e-12) << "trial " << trial;
    // And ABA inverts RNEA.
    const Eigen::VectorXd a = Eigen::VectorXd::Random(tree.nv());
    const Eigen::VectorXd tauA = core::rnea(tree, d, q, v, a, &fext);
    EXPECT_LT(relativeError(core::aba(tree, d, q, v, tauA, &fext), a), 1e-12) << "trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(FixedAndFloating, Aba, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "floating" : "fixed"; });

TEST(Aba, DoublePendulumMatchesClosedForm) {
  // Two links in the x–y plane, revolute about z, gravity −g e_y; link k has length l_k, mass m_k,
  // CoM at c_k along its x axis and inertia J_k about the CoM's z axis. Textbook equations
  // (e.g. Spong, Robot Modeling and Control, §7.3), with q₁ from the x axis and q₂ relative:
  //   M₁₁ = J₁ + J₂ + m₁c₁² + m₂(l₁² + c₂² + 2 l₁c₂ cos q₂),  M₁₂ = J₂ + m₂(c₂² + l₁c₂ cos q₂),
  //   M₂₂ = J₂ + m₂c₂²,  h₁ = −m₂l₁c₂ sin q₂ (2 q̇₁q̇₂ + q̇₂²) + (m₁c₁ + m₂l₁) g cos q₁ + m₂c₂ g cos(q₁+q₂),
  //   h₂ = m₂l₁c₂ sin q₂ q̇₁² + m₂c₂ g cos(q₁+q₂);  q̈ = M⁻¹(τ − h) by Cramer's rule.
  const double g = 9.81, l1 = 0.7, m1 = 1.3, c1 = 0.3, J1 = 0.05, m2 = 0.8, c2 = 0.45, J2 = 0.02;
  core::KinematicTree tree(Eigen::Vector3d(0.0, -g, 0.0));
  for (int k = 0; k < 2; ++k) {
    core::TreeBody b;
    b.name = "link" + std::to_string(k);
    b.parent = k - 1;
    b.jointOrigin = Eigen::Vector3d(k == 0 ? 0.0 : l1, 0.0, 0.0);
    b.inertia.mass = k == 0 ? m1 : m2;
    b.inertia.com = Eigen::Vector3d(k == 0 ? c1 : c2, 0.0, 0.0);
    const double J = k == 0 ? J1 : J2;
    b.inertia.inertia = Eigen::Vector3d(0.01, J - 0.005, J).asDiagonal();  // only J matters in the plane
    tree.addBody(b);
  }
  core::TreeData d(tree);
  const Eigen::Vector2d q(0.4, -1.1), qd(0.9, -1.7), tau(2.0, -0.6);
  const double C2 = std::cos(q[1]), S2 = std::sin(q[1]);
  const double M11 = J1 + J2 + m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2.0 * l1 * c2 * C2);
  const double M12 = J2 + m2 * (c2 * c2 + l1 * c2 * C2), M22 = J2 + m2 * c2 * c2;
  const double h1 = -m2 * l1 * c2 * S2 * (2.0 * qd[0] * qd[1] + qd[1] * qd[1]) + (m1 * c1 + m2 * l1) * g * std::cos(q[0]) +
                    m2 * c2 * g * std::cos(q[0] + q[1]);
  const double h2 = m2 * l1 * c2 * S2 * qd[0] * qd[0] + m2 * c2 * g * std::cos(q[0] + q[1]);
  const double r1 = tau[0] - h1, r2 = tau[1] - h2, det = M11 * M22 - M12 * M12;
  const Eigen::Vector2d expected((M22 * r1 - M12 * r2) / det, (M11 * r2 - M12 * r1) / det);
  const Eigen::VectorXd a = core::aba(tree, d, Eigen::VectorXd(q), Eigen::VectorXd(qd), Eigen::VectorXd(tau));
  // O(10) terms of O(10): round-off only.
  EXPECT_LT((a - expected).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, expected.cwiseAbs().maxCoeff())) << a.transpose();
}

}  // namespace
}  // namespace mechsim::test
