#include "mechsim/core/tree_energy.hpp"

namespace mechsim::core {

double kineticEnergy(const KinematicTree& model, const TreeData& d) {
  double e = 0.0;
  for (std::size_t k = 0; k < static_cast<std::size_t>(model.bodyCount()); ++k)
    e += 0.5 * d.V[k].dot(d.I0[k] * d.V[k]);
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
  for (std::size_t k = 0; k < static_cast<std::size_t>(model.bodyCount()); ++k) h += d.I0[k] * d.V[k];
  h.head<3>() -= centerOfMass(model, d).cross(h.tail<3>());
  return h;
}

}  // namespace mechsim::core
