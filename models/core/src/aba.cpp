#include "mechsim/core/aba.hpp"

#include <Eigen/Cholesky>

#include "joint_motion.hpp"
#include "mechsim/core/argument_checks.hpp"
#include "mechsim/core/joint_transforms.hpp"

namespace mechsim::core {

namespace {

// Pass 1 for body i: velocity, velocity product, and the body alone as its articulated body.
template <int Axis>
MECHSIM_BODY_KERNEL void velocityStep(const KinematicTree& model, TreeData& d, int i, const Eigen::VectorXd& v,
                                      const std::vector<Vector6d>* fext) {
  const TreeBody& b = model.body(i);
  const auto k = static_cast<std::size_t>(i);
  const SpatialTransform& X = d.Xup[k];
  const Vector6d vJ = detail::motionSubspaceTimes<Axis>(model, i, X, v);
  if (b.parent < 0)
    d.v[k] = vJ;
  else
    d.v[k] = X.applyMotion<Axis>(d.v[static_cast<std::size_t>(b.parent)]) + vJ;
  d.c[k] = detail::velocityProduct<Axis>(model, i, X, d.v[k], vJ, v);
  const SpatialInertia& I = model.spatialInertia(i);
  d.IA[k] = ArticulatedInertia::of(I);
  d.f[k] = forceCross(d.v[k], I * d.v[k]);  // pA, the bias force
  if (fext) d.f[k] -= detail::worldForceInBody(d, k, (*fext)[k]);
}

// Pass 2 for body i: its joint's U = IA S, D⁻¹ and u = τ − Sᵀ pA (revolute), then what the joint
// cannot resist goes to the parent: Ia = IA − U D⁻¹ Uᵀ, pa = pA + Ia c + U D⁻¹ u.
template <int Axis>
MECHSIM_BODY_KERNEL void articulateStep(const KinematicTree& model, TreeData& d, int i, const Eigen::VectorXd& tau) {
  const TreeBody& b = model.body(i);
  const auto k = static_cast<std::size_t>(i);
  const SpatialTransform& X = d.Xup[k];
  if (b.joint == JointType::revolute) {
    const int vi = b.vIndex;
    if constexpr (Axis >= 0) {
      d.U[k] = d.IA[k].column<Axis>();
      d.Dinv[vi] = 1.0 / d.U[k][Axis];
      d.u[vi] = tau[vi] - d.f[k][Axis];
    } else {
      d.U[k] = d.IA[k].timesAngular(b.axis);
      d.Dinv[vi] = 1.0 / b.axis.dot(d.U[k].head<3>());
      d.u[vi] = tau[vi] - b.axis.dot(d.f[k].head<3>());
    }
  }
  if (b.parent < 0) return;  // includes the free flyer
  ArticulatedInertia Ia = d.IA[k];
  Vector6d pa = d.f[k];
  if (b.joint == JointType::revolute) {
    const int vi = b.vIndex;
    Ia.subtractOuter(d.U[k], d.Dinv[vi]);
    pa += Ia * d.c[k] + (d.Dinv[vi] * d.u[vi]) * d.U[k];
  }
  const auto pk = static_cast<std::size_t>(b.parent);
  d.IA[pk] += Ia.transposeTransformed<Axis>(X);
  d.f[pk] += X.applyTransposeForce<Axis>(pa);
}

// Pass 3 for body i: its acceleration and joint acceleration (revolute; a free flyer is solved
// in aba itself).
template <int Axis>
MECHSIM_BODY_KERNEL void accelerationStep(const KinematicTree& model, TreeData& d, int i, const Vector6d& a0) {
  const TreeBody& b = model.body(i);
  const auto k = static_cast<std::size_t>(i);
  const SpatialTransform& X = d.Xup[k];
  d.a[k] = X.applyMotion<Axis>(b.parent < 0 ? a0 : d.a[static_cast<std::size_t>(b.parent)]) + d.c[k];
  if (b.joint != JointType::revolute) return;
  const int vi = b.vIndex;
  d.ddq[vi] = d.Dinv[vi] * (d.u[vi] - d.U[k].dot(d.a[k]));
  d.a[k] += detail::motionSubspaceTimes<Axis>(model, i, X, d.ddq);
}

}  // namespace

const Eigen::VectorXd& aba(const KinematicTree& model, TreeData& d, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& v, const Eigen::VectorXd& tau,
                           const std::vector<Vector6d>* fext) {
  checkTreeArguments("aba", model, d, q, {{"v", &v}, {"tau", &tau}}, fext);
  jointTransforms(model, d, q, fext != nullptr);
  const int n = model.bodyCount();
  for (int i = 0; i < n; ++i)
    withAxis(d.Xup[static_cast<std::size_t>(i)].axis,
             [&](auto tag) { velocityStep<decltype(tag)::value>(model, d, i, v, fext); });
  // Leaves to root: children have larger indices.
  for (int i = n - 1; i >= 0; --i)
    withAxis(d.Xup[static_cast<std::size_t>(i)].axis,
             [&](auto tag) { articulateStep<decltype(tag)::value>(model, d, i, tau); });
  // Root to leaves, with gravity as an upward acceleration of the world.
  Vector6d a0;
  a0 << Eigen::Vector3d::Zero(), -model.gravity();
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    withAxis(d.Xup[k].axis, [&](auto tag) { accelerationStep<decltype(tag)::value>(model, d, i, a0); });
    const TreeBody& b = model.body(i);
    if (b.joint != JointType::freeFlyer) continue;
    // The root alone: IA a = S⁻ᵀ τ − pA with S = diag(E, E), so S⁻ᵀ = S and q̈ = Sᵀ (a − a').
    const Eigen::Matrix3d& E = d.Xup[k].E;
    Vector6d fJ;
    fJ << E * tau.segment<3>(b.vIndex), E * tau.segment<3>(b.vIndex + 3);
    const Vector6d a = d.IA[k].matrix().llt().solve(fJ - d.f[k]);
    const Vector6d da = a - d.a[k];
    d.ddq.segment<3>(b.vIndex).noalias() = E.transpose() * da.head<3>();
    d.ddq.segment<3>(b.vIndex + 3).noalias() = E.transpose() * da.tail<3>();
    d.a[k] = a;
  }
  return d.ddq;
}

}  // namespace mechsim::core
