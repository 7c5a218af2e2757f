#include "mechsim/core/rnea.hpp"

#include "joint_motion.hpp"
#include "mechsim/core/joint_transforms.hpp"

namespace mechsim::core {

const Eigen::VectorXd& rnea(const KinematicTree& model, TreeData& d, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                            const std::vector<Vector6d>* fext) {
  jointTransforms(model, d, q, fext != nullptr);
  // Gravity as an upward acceleration of the world (RBDA §5.3): no body needs its own weight term.
  Vector6d a0;
  a0 << Eigen::Vector3d::Zero(), -model.gravity();
  for (int i = 0; i < model.bodyCount(); ++i) {
    const TreeBody& b = model.body(i);
    const auto k = static_cast<std::size_t>(i);
    const SpatialTransform& X = d.Xup[k];
    const Vector6d vJ = detail::motionSubspaceTimes(model, i, X, v);
    if (b.parent < 0) {
      d.v[k] = vJ;
      d.a[k] = X.applyMotion(a0);
    } else {
      const auto pk = static_cast<std::size_t>(b.parent);
      d.v[k] = X.applyMotion(d.v[pk]) + vJ;
      d.a[k] = X.applyMotion(d.a[pk]);
    }
    d.a[k] += detail::motionSubspaceTimes(model, i, X, a) + detail::velocityProduct(model, i, X, d.v[k], vJ, v);
    // Newton–Euler in body coordinates: f = I a + v ×* (I v) − f_ext.
    const SpatialInertia& I = model.spatialInertia(i);
    d.f[k] = I * d.a[k] + forceCross(d.v[k], I * d.v[k]);
    if (fext) d.f[k] -= detail::worldForceInBody(d, k, (*fext)[k]);
  }
  for (int i = model.bodyCount() - 1; i >= 0; --i) {
    const TreeBody& b = model.body(i);
    const auto k = static_cast<std::size_t>(i);
    detail::motionSubspaceTransposeTimes(model, i, d.Xup[k], d.f[k], d.tau);
    if (b.parent >= 0) d.f[static_cast<std::size_t>(b.parent)] += d.Xup[k].applyTransposeForce(d.f[k]);
  }
  return d.tau;
}

const Eigen::VectorXd& nonLinearEffects(const KinematicTree& model, TreeData& data, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& v, const std::vector<Vector6d>* fext) {
  return rnea(model, data, q, v, data.zeroAcceleration, fext);
}

}  // namespace mechsim::core
