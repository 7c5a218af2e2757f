#include "mechsim/rrrur3/chain_dynamics.hpp"

#include "mechsim/core/crba.hpp"
#include "mechsim/core/rnea.hpp"
#include "mechsim/core/tree_energy.hpp"
#include "mechsim/core/tree_kinematics.hpp"
#include "mechsim/rrrur3/body_loads.hpp"

namespace mechsim::rrrur3 {

namespace {

core::BodyInertia inertiaOf(const core::RigidBodyInertia& b) { return {b.mass, b.centerOfMass, b.inertia}; }

// Chain i as bodies 1, 2, 3, the massless U cross, 4 and the platform share (in frame 14).
core::KinematicTree chainTree(const Model& model, int i, double share) {
  const ChainGeometry& g = model.chain[i];
  core::KinematicTree tree(model.gravity);
  const std::string chain = "chain" + std::to_string(i + 1) + ".";
  const auto add = [&](const char* body, const char* joint, int parent, const Eigen::Vector3d& origin,
                       const Eigen::Matrix3d& rotation, const Eigen::Vector3d& axis, const core::BodyInertia& in) {
    core::TreeBody b;
    b.name = chain + body;
    b.jointName = chain + joint;
    b.parent = parent;
    b.jointOrigin = origin;
    b.jointRotation = rotation;
    b.axis = axis;
    b.inertia = in;
    tree.addBody(b);
  };
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  add("body1", "theta54", -1, g.O4, g.R4, z, inertiaOf(g.links[0]));
  add("body2", "theta76", 0, g.h65 * y, I, x, inertiaOf(g.links[1]));
  add("body3", "theta98", 1, g.h87 * y, I, x, inertiaOf(g.links[2]));
  add("cross", "theta1110", 2, g.h109 * y, I, x, core::BodyInertia{});
  add("body4", "theta1211", 3, Eigen::Vector3d::Zero(), I, z, inertiaOf(g.links[3]));
  const core::RigidBodyInertia& p = model.platform;
  const core::BodyInertia platformShare{share * p.mass, g.h1514 * y + g.R17in14 * p.centerOfMass,
                                        share * g.R17in14 * p.inertia * g.R17in14.transpose()};
  add("platform", "theta1413", 4, g.h1312 * y, I, z, platformShare);
  return tree;
}

}  // namespace

OpenChainDynamics::OpenChainDynamics(const Model& model, const PlatformShares& shares)
    : model_(model), shares_(shares), q_(kChainJoints), v_(kChainJoints), a_(kChainJoints),
      fext_(kChainJoints, core::Vector6d::Zero()) {
  for (int i = 0; i < kChains; ++i) {
    trees_[i] = chainTree(model, i, shares[i]);
    data_.emplace_back(trees_[i]);
  }
}

Vector6d OpenChainDynamics::inverseDynamics(int i, const ChainFrames& f, const Vector6d& q, const Vector6d& qd,
                                            const Vector6d& qdd, const Vector6d& fe) const {
  q_ = q;
  v_ = qd;
  a_ = qdd;
  const core::Wrench applied = externalLoadWorld(model_, f.R17, fe);
  fext_[kPlatformJoint] = core::spatialForceAt(f.P, shares_[i] * applied.moment, shares_[i] * applied.force);
  return core::rnea(trees_[i], data_[i], q_, v_, a_, &fext_);
}

Matrix6d OpenChainDynamics::massMatrix(int i, const Vector6d& q) const {
  q_ = q;
  return core::crba(trees_[i], data_[i], q_);
}

double OpenChainDynamics::energy(int i, const Vector6d& q, const Vector6d& qd) const {
  q_ = q;
  v_ = qd;
  core::forwardKinematics(trees_[i], data_[i], q_, v_);
  return core::kineticEnergy(trees_[i], data_[i]) + core::potentialEnergy(trees_[i], data_[i]);
}

}  // namespace mechsim::rrrur3
