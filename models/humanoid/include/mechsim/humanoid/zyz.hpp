#pragma once
// Z-Y-Z at the interface (humanoid.md §7): the plugin integrates a quaternion and reports ZYZ. At θ ≈ 0 or
// θ ≈ π (|sin θ| < tol) φ and ψ are not separable: ψ = 0 and φ takes the whole rotation about z,
// and the result says so, so that callers can warn naming the convention. There E (det E = −sin θ)
// has no inverse either, so the ZYZ rates of an angular velocity are NaN.
#include <string>

#include <Eigen/Core>

namespace mechsim::humanoid {

struct ZyzAngles {
  Eigen::Vector3d angles = Eigen::Vector3d::Zero();  // (φ, θ, ψ)
  bool degenerate = false;
};

ZyzAngles matrixToZyzInterface(const Eigen::Matrix3d& R, double tol);
// "ZYZ degenerate at θ = … (ψ set to 0)" for `what`, e.g. "pelvis".
std::string zyzWarning(const std::string& what, const ZyzAngles& z);

struct ZyzRates {
  Eigen::Vector3d rates = Eigen::Vector3d::Zero();  // (φ̇, θ̇, ψ̇)
  bool singular = false;                             // |sin θ| < tol: rates are NaN
};

// (φ̇, θ̇, ψ̇) = E(φ, θ)⁻¹ ω for the world angular velocity ω at `angles` (φ, θ, ψ); NaN when
// |sin θ| < tol.
ZyzRates angularVelocityToZyzInterface(const Eigen::Vector3d& angles, const Eigen::Vector3d& omega, double tol);
// "ZYZ rates singular at theta_c = … rad (|sin theta_c| < zyz.singular_tol = …): <what>.phi.dot,
// <what>.theta.dot, <what>.psi.dot are NaN" for `what`, e.g. "pelvis".
std::string zyzRatesWarning(const std::string& what, double theta, double tol);

}  // namespace mechsim::humanoid
