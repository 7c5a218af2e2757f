#include "mechsim/core/tree_energy.hpp"

namespace mechsim::core {

namespace {

// Body k's spatial momentum about O, [L_O; P] (world): P = m v_G, L_O = c × P + I_G ω, with the
// CoM velocity v_G = v_O + ω × c and I_G rotated to world axes.
Vector6d bodyMomentum(const KinematicTree& model, const TreeData& d, std::size_t k) {
  const BodyInertia& inertia = model.body(static_cast<int>(k)).inertia;
  const Eigen::Vector3d omega = d.V[k].head<3>();
  const Eigen::Vector3d P = inertia.mass * (d.V[k].tail<3>() + omega.cross(d.com[k]));
  Vector6d h;
  h.head<3>() = d.com[k].cross(P) + d.R[k] * (inertia.inertia * (d.R[k].transpose() * omega));
  h.tail<3>() = P;
  return h;
}

}  // namespace

double kineticEnergy(const KinematicTree& model, const TreeData& d) {
  double e = 0.0;  // ½ Vᵀ I_O V = ½ V · h_O
  for (std::size_t k = 0; k < static_cast<std::size_t>(model.bodyCount()); ++k)
    e += 0.5 * d.V[k].dot(bodyMomentum(model, d, k));
  return e;
}

double potentialEnergy(const KinematicTree& model, const TreeData& d) {
  double e = 0.0;
  for (int i = 0; i < model.bodyCount(); ++i)
    e -= model.body(i).inertia.mass * model.gravity().dot(d.com[static_cast<std::size_t>(i)]);
  return e;
}

Eigen::Vector3d centerOfMass(const KinematicTree& model, const TreeData& d) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int i = 0; i < model.bodyCount(); ++i) c += model.body(i).inertia.mass * d.com[static_cast<std::size_t>(i)];
  return c / model.totalMass();
}

Vector6d centroidalMomentum(const KinematicTree& model, const TreeData& d) {
  Vector6d h = Vector6d::Zero();  // [L_O; P]
  for (std::size_t k = 0; k < static_cast<std::size_t>(model.bodyCount()); ++k) h += bodyMomentum(model, d, k);
  h.head<3>() -= centerOfMass(model, d).cross(h.tail<3>());
  return h;
}

}  // namespace mechsim::core
