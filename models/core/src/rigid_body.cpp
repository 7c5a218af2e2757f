#include "mechsim/core/rigid_body.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <sstream>

#include "mechsim/core/error.hpp"

namespace mechsim::core {

Wrench inertialWrench(const RigidBodyInertia& body, const Eigen::Matrix3d& R, const Eigen::Vector3d& comAcceleration,
                      const Eigen::Vector3d& omega, const Eigen::Vector3d& alpha, const Eigen::Vector3d& gravity) {
  const Eigen::Matrix3d Iw = R * body.inertia * R.transpose();
  return {body.mass * (comAcceleration - gravity), Iw * alpha + omega.cross(Iw * omega)};
}

void requirePhysicalInertia(const Eigen::Matrix3d& I, const std::string& name) {
  std::ostringstream why;
  const double scale = I.cwiseAbs().maxCoeff();
  if (!I.allFinite()) {
    why << name << " has non-finite entries";
  } else if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) {
    why << name << " is not symmetric";
  } else if (Eigen::LLT<Eigen::Matrix3d>(I).info() != Eigen::Success) {
    why << name << " is not positive definite";
  } else {
    const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    for (int k = 0; k < 3; ++k)
      if (p[k] > p[(k + 1) % 3] + p[(k + 2) % 3] + 1e-12 * scale) {
        why << name << " violates the triangle inequality of principal moments (" << p.transpose() << ")";
        break;
      }
  }
  if (!why.str().empty()) throw InvalidInputError(why.str());
}

double kineticEnergy(const RigidBodyInertia& body, const Eigen::Matrix3d& R, const Eigen::Vector3d& comVelocity,
                     const Eigen::Vector3d& omega) {
  return 0.5 * body.mass * comVelocity.squaredNorm() + 0.5 * omega.dot(R * body.inertia * R.transpose() * omega);
}

}  // namespace mechsim::core
