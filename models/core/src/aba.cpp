#include "mechsim/core/aba.hpp"

#include <Eigen/Cholesky>

#include "joint_motion.hpp"
#include "mechsim/core/joint_transforms.hpp"

namespace mechsim::core {

const Eigen::VectorXd& aba(const KinematicTree& model, TreeData& d, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& v, const Eigen::VectorXd& tau,
                           const std::vector<Vector6d>* fext) {
  jointTransforms(model, d, q, fext != nullptr);
  const int n = model.bodyCount();
  // Pass 1: velocities, velocity products, and each body alone as its articulated body.
  for (int i = 0; i < n; ++i) {
    const TreeBody& b = model.body(i);
    const auto k = static_cast<std::size_t>(i);
    const SpatialTransform& X = d.Xup[k];
    const Vector6d vJ = detail::motionSubspaceTimes(model, i, X, v);
    d.v[k] = b.parent < 0 ? vJ : Vector6d(X.applyMotion(d.v[static_cast<std::size_t>(b.parent)]) + vJ);
    d.c[k] = detail::velocityProduct(model, i, X, d.v[k], vJ, v);
    const SpatialInertia& I = model.spatialInertia(i);
    d.IA[k] = I.matrix();
    d.f[k] = forceCross(d.v[k], I * d.v[k]);  // pA, the bias force
    if (fext) d.f[k] -= detail::worldForceInBody(d, k, (*fext)[k]);
  }
  // Pass 2: articulated inertias and bias forces, leaves to root; each parent receives what its
  // child's joint cannot resist: Ia = IA − U D⁻¹ Uᵀ, pa = pA + Ia c + U D⁻¹ u.
  for (int i = n - 1; i >= 0; --i) {
    const TreeBody& b = model.body(i);
    const auto k = static_cast<std::size_t>(i);
    if (b.joint == JointType::freeFlyer) continue;  // a root: nothing to pass on
    Matrix6d Ia = d.IA[k];
    Vector6d pa = d.f[k];
    if (b.joint == JointType::revolute) {
      const int axis = model.axisIndex(i);
      const int vi = b.vIndex;
      d.U[k] = axis >= 0 ? Vector6d(d.IA[k].col(axis)) : Vector6d(d.IA[k].leftCols<3>() * b.axis);
      d.Dinv[vi] = 1.0 / (axis >= 0 ? d.U[k][axis] : b.axis.dot(d.U[k].head<3>()));
      d.u[vi] = tau[vi] - (axis >= 0 ? d.f[k][axis] : b.axis.dot(d.f[k].head<3>()));
      if (b.parent < 0) continue;
      Ia.noalias() -= (d.Dinv[vi] * d.U[k]) * d.U[k].transpose();
      pa.noalias() += Ia * d.c[k];
      pa += (d.Dinv[vi] * d.u[vi]) * d.U[k];
    }
    if (b.parent < 0) continue;
    const auto pk = static_cast<std::size_t>(b.parent);
    d.IA[pk] += transposeTransformInertia(d.Xup[k], Ia);
    d.f[pk] += d.Xup[k].applyTransposeForce(pa);
  }
  // Pass 3: accelerations, root to leaves, with gravity as an upward acceleration of the world.
  Vector6d a0;
  a0 << Eigen::Vector3d::Zero(), -model.gravity();
  for (int i = 0; i < n; ++i) {
    const TreeBody& b = model.body(i);
    const auto k = static_cast<std::size_t>(i);
    const SpatialTransform& X = d.Xup[k];
    d.a[k] = X.applyMotion(b.parent < 0 ? a0 : d.a[static_cast<std::size_t>(b.parent)]) + d.c[k];
    switch (b.joint) {
      case JointType::revolute: {
        const int vi = b.vIndex;
        d.ddq[vi] = d.Dinv[vi] * (d.u[vi] - d.U[k].dot(d.a[k]));
        d.a[k] += detail::motionSubspaceTimes(model, i, X, d.ddq);
        break;
      }
      case JointType::freeFlyer: {
        // The root alone: IA a = S⁻ᵀ τ − pA with S = diag(E, E), so S⁻ᵀ = S and q̈ = Sᵀ (a − a').
        Vector6d fJ;
        fJ << X.E * tau.segment<3>(b.vIndex), X.E * tau.segment<3>(b.vIndex + 3);
        const Vector6d a = d.IA[k].llt().solve(fJ - d.f[k]);
        const Vector6d da = a - d.a[k];
        d.ddq.segment<3>(b.vIndex).noalias() = X.E.transpose() * da.head<3>();
        d.ddq.segment<3>(b.vIndex + 3).noalias() = X.E.transpose() * da.tail<3>();
        d.a[k] = a;
        break;
      }
      case JointType::fixed: break;
    }
  }
  return d.ddq;
}

}  // namespace mechsim::core
