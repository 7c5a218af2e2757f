// V21: the thesis's ZYZ base form. With θ̇_zyz = [φ̇, θ̇, ψ̇, ẋ_c, ẏ_c, ż_c, θ̇_1 … θ̇_22] and
// ν = D θ̇_zyz, D = blockdiag(E(φ, θ), 1), the ZYZ complement is T_zyz = T D with
// Ṫ_zyz = Ṫ D + T Ḋ. Its b, assembled here term by term as the thesis writes it
// (T_zyzᵀ[M(T_zyz θ̈ + Ṫ_zyz θ̇) + W M T_zyz θ̇ − w^G]), must equal Dᵀ times the ω-form b of the
// model at ν̇ = D θ̈ + Ḋ θ̇. Ḋ comes from a central difference of E along the motion, so the
// analytic ZYZ rate algebra is checked against an independent derivative. Away from θ_c = 0.
#include <gtest/gtest.h>

#include "humanoid_test_util.hpp"
#include "mechsim/core/rotations.hpp"
#include "mechsim/humanoid/noc.hpp"
#include "mechsim/test/finite_difference.hpp"

namespace mechsim::test {
namespace {

using namespace humanoid;

Eigen::MatrixXd baseMap(const Eigen::Matrix3d& E) {
  Eigen::MatrixXd D = Eigen::MatrixXd::Identity(kNv, kNv);
  D.topLeftCorner<3, 3>() = E;
  return D;
}

TEST(HumanoidNoc, ZyzFormGivesTheSameBAsTheOmegaFormMappedByE) {
  const HumanoidModel model;
  NocDynamics noc(model);
  std::mt19937 rng(2121);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q = randomHumanoidState(rng);
    // ZYZ angles with θ_c in [0.3, 2.8]: |sin θ_c| ≥ 0.29, far from the singular θ_c = 0, π.
    const Eigen::Vector3d zyz(3.0 * u(rng), 1.55 + 1.25 * u(rng), 3.0 * u(rng));
    const Eigen::Quaterniond quat(core::zyzToMatrix(zyz));
    q.head<4>() << quat.w(), quat.x(), quat.y(), quat.z();
    const Eigen::VectorXd thetaDot = Eigen::VectorXd::Random(kNv), thetaDdot = Eigen::VectorXd::Random(kNv);
    const Eigen::Matrix3d E = core::zyzRateMatrix(zyz);
    const Eigen::MatrixXd D = baseMap(E);
    // Ḋ = dE/dt along ż = θ̇_zyz[0:3]; h = 1e-5 on O(1) entries: error ~1e-10.
    const Eigen::Vector3d zdot = thetaDot.head<3>();
    const Eigen::Matrix3d Edot =
        (core::zyzRateMatrix(zyz + 1e-5 * zdot) - core::zyzRateMatrix(zyz - 1e-5 * zdot)) / 2e-5;
    Eigen::MatrixXd Ddot = Eigen::MatrixXd::Zero(kNv, kNv);
    Ddot.topLeftCorner<3, 3>() = Edot;
    const Eigen::VectorXd v = D * thetaDot;
    noc.update(q, v);
    const Eigen::VectorXd bOmega = noc.b(D * thetaDdot + Ddot * thetaDot, Eigen::VectorXd::Zero(6 * kBodyCount));

    // ZYZ form, term by term: M = blockdiag(I_Gk, m_k 1), W = blockdiag(Ω_k, 0), w^G = [0; m_k g].
    const Eigen::MatrixXd Tz = noc.T() * D, Tzdot = noc.Tdot() * D + noc.T() * Ddot;
    const Eigen::VectorXd t = Tz * thetaDot, tdot = Tz * thetaDdot + Tzdot * thetaDot;
    Eigen::VectorXd rhs(6 * kBodyCount);
    for (int k = 0; k < kBodyCount; ++k) {
      const auto& b = model.tree().body(k).inertia;
      const Eigen::Matrix3d R = noc.data().R[static_cast<std::size_t>(k)];
      const Eigen::Matrix3d IG = R * b.inertia * R.transpose();
      const Eigen::Vector3d w = t.segment<3>(6 * k);
      rhs.segment<3>(6 * k) = IG * tdot.segment<3>(6 * k) + w.cross(IG * w);
      rhs.segment<3>(6 * k + 3) = b.mass * tdot.segment<3>(6 * k + 3) - b.mass * model.tree().gravity();
    }
    const Eigen::VectorXd bZyz = Tz.transpose() * rhs;
    // O(100) N·m rows; the finite-difference Ḋ (~1e-10) times the inertia: 1e-8 relative.
    EXPECT_LT(relativeError(bZyz, D.transpose() * bOmega), 1e-8) << trial;
    // The mapping is not trivial: the base rotational rows change under Eᵀ.
    EXPECT_GT((bOmega.head<3>() - E.transpose() * bOmega.head<3>()).norm(), 1e-6) << trial;
  }
}

}  // namespace
}  // namespace mechsim::test
