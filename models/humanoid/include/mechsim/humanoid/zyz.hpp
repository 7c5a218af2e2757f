#pragma once
// Z-Y-Z at the interface (spec §7): the plugin integrates a quaternion and reports ZYZ. At θ ≈ 0 or
// θ ≈ π (|sin θ| < tol) φ and ψ are not separable: ψ = 0 and φ takes the whole rotation about z,
// and the result says so, so that callers can warn naming the convention.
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

}  // namespace mechsim::humanoid
