#include "mechsim/rrrur3/chain_dynamics.hpp"

namespace mechsim::rrrur3 {

Vector6d chainInverseDynamics(const Model& model, int chain, const ChainFrames& f, const Vector6d& qd,
                              const Vector6d& qdd, const Vector6d& fe, double share) {
  const ChainMotion m = chainMotion(f, qd, qdd);
  std::array<BodyLoad, kLinks> links;
  for (int b = 0; b < kLinks; ++b) links[b] = linkLoad(model, chain, b, f, m);
  const BodyLoad platform = platformLoad(model, f, m, share);
  const core::Wrench applied = externalLoadWorld(model, f.R17, fe);
  // The tip carries the platform share's D minus its share of F_e, about P.
  core::Wrench tip;
  tip.force = platform.dAlembert.force - share * applied.force;
  tip.moment = platform.dAlembert.moment + (platform.cog - f.P).cross(platform.dAlembert.force) - share * applied.moment;
  return jointTorques(f, links, tip);
}

Matrix6d chainMassMatrix(const Model& model, int chain, const ChainFrames& f, double share) {
  const Vector6d zero = Vector6d::Zero();
  const Vector6d bias = chainInverseDynamics(model, chain, f, zero, zero, zero, share);
  Matrix6d M;
  for (int k = 0; k < kChainJoints; ++k)
    M.col(k) = chainInverseDynamics(model, chain, f, zero, Vector6d::Unit(k), zero, share) - bias;
  return M;
}

double chainEnergy(const Model& model, int chain, const ChainFrames& f, const Vector6d& qd, double share) {
  const ChainMotion m = chainMotion(f, qd, Vector6d::Zero());
  double energy = 0.0;
  const auto add = [&](const core::RigidBodyInertia& body, int j, const Eigen::Matrix3d& R) {
    const Eigen::Vector3d cog = f.point[j] + R * body.centerOfMass;
    energy += core::kineticEnergy(body, R, m.velocity(f, j, cog), m.omega[j]) - body.mass * model.gravity.dot(cog);
  };
  for (int b = 0; b < kLinks; ++b) add(model.chain[chain].links[b], kLinkJoint[b], f.linkRotation(b));
  core::RigidBodyInertia platform = model.platform;
  platform.mass *= share;
  platform.inertia *= share;
  // Frame 17 has its origin at P (link frames at their joint point o_j).
  const Eigen::Vector3d cog = f.P + f.R17 * platform.centerOfMass;
  energy += core::kineticEnergy(platform, f.R17, m.velocity(f, kPlatformJoint, cog), m.omega[kPlatformJoint]) -
            platform.mass * model.gravity.dot(cog);
  return energy;
}

}  // namespace mechsim::rrrur3
