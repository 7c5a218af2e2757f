#include "mechsim/core/rnea.hpp"

#include "joint_motion.hpp"
#include "mechsim/core/argument_checks.hpp"
#include "mechsim/core/joint_transforms.hpp"

namespace mechsim::core {

namespace {

// One body of the forward pass: velocity, acceleration (gravity included as the world's upward
// acceleration a0) and the Newton–Euler force f = I a + v ×* (I v) − f_ext, in body coordinates.
template <int Axis>
MECHSIM_BODY_KERNEL void forwardStep(const KinematicTree& model, TreeData& d, int i, const Eigen::VectorXd& v,
                                     const Eigen::VectorXd& a, const Vector6d& a0, const std::vector<Vector6d>* fext) {
  const TreeBody& b = model.body(i);
  const auto k = static_cast<std::size_t>(i);
  const SpatialTransform& X = d.Xup[k];
  const Vector6d vJ = detail::motionSubspaceTimes<Axis>(model, i, X, v);
  if (b.parent < 0) {
    d.v[k] = vJ;
    d.a[k] = X.applyMotion<Axis>(a0);
  } else {
    const auto pk = static_cast<std::size_t>(b.parent);
    d.v[k] = X.applyMotion<Axis>(d.v[pk]) + vJ;
    d.a[k] = X.applyMotion<Axis>(d.a[pk]);
  }
  d.a[k] += detail::motionSubspaceTimes<Axis>(model, i, X, a) + detail::velocityProduct<Axis>(model, i, X, d.v[k], vJ, v);
  const SpatialInertia& I = model.spatialInertia(i);
  d.f[k] = I * d.a[k] + forceCross(d.v[k], I * d.v[k]);
  if (fext) d.f[k] -= detail::worldForceInBody(d, k, (*fext)[k]);
}

// One body of the backward pass: its joint's share τ = Sᵀ f, the rest to the parent.
template <int Axis>
MECHSIM_BODY_KERNEL void backwardStep(const KinematicTree& model, TreeData& d, int i) {
  const TreeBody& b = model.body(i);
  const auto k = static_cast<std::size_t>(i);
  const SpatialTransform& X = d.Xup[k];
  detail::motionSubspaceTransposeTimes<Axis>(model, i, X, d.f[k], d.tau);
  if (b.parent >= 0) d.f[static_cast<std::size_t>(b.parent)] += X.applyTransposeForce<Axis>(d.f[k]);
}

}  // namespace

const Eigen::VectorXd& rnea(const KinematicTree& model, TreeData& d, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                            const std::vector<Vector6d>* fext) {
  checkTreeArguments("rnea", model, d, q, {{"v", &v}, {"a", &a}}, fext);
  jointTransforms(model, d, q, fext != nullptr);
  // Gravity as an upward acceleration of the world (RBDA §5.3): no body needs its own weight term.
  Vector6d a0;
  a0 << Eigen::Vector3d::Zero(), -model.gravity();
  for (int i = 0; i < model.bodyCount(); ++i)
    withAxis(d.Xup[static_cast<std::size_t>(i)].axis,
             [&](auto tag) { forwardStep<decltype(tag)::value>(model, d, i, v, a, a0, fext); });
  for (int i = model.bodyCount() - 1; i >= 0; --i)
    withAxis(d.Xup[static_cast<std::size_t>(i)].axis, [&](auto tag) { backwardStep<decltype(tag)::value>(model, d, i); });
  return d.tau;
}

const Eigen::VectorXd& nonLinearEffects(const KinematicTree& model, TreeData& data, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& v, const std::vector<Vector6d>* fext) {
  return rnea(model, data, q, v, data.zeroAcceleration, fext);
}

}  // namespace mechsim::core
