#include "mechsim/core/kinematic_tree.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "mechsim/core/error.hpp"

namespace mechsim::core {

namespace {

void validateInertia(const std::string& bodyName, const BodyInertia& in) {
  auto fail = [&](const std::string& why) {
    throw InvalidInputError("kinematic tree: body '" + bodyName + "': " + why);
  };
  if (!std::isfinite(in.mass) || in.mass < 0.0) fail("mass must be finite and >= 0");
  if (!in.com.allFinite() || !in.inertia.allFinite()) fail("non-finite CoM or inertia");
  if ((in.inertia - in.inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + in.inertia.norm()))
    fail("inertia is not symmetric");
  if (in.mass == 0.0) {
    if (in.inertia.norm() != 0.0) fail("zero mass with non-zero inertia");
    return;
  }
  // Principal moments must be >= 0 and satisfy the triangle inequality I1 + I2 >= I3.
  const Eigen::Vector3d d = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(in.inertia).eigenvalues();
  const double tol = 1e-12 * std::max(1.0, d.maxCoeff());
  if (d.minCoeff() < -tol) fail("inertia is not positive semidefinite");
  if (d[0] + d[1] < d[2] - tol) fail("principal moments violate the triangle inequality");
}

}  // namespace

int KinematicTree::jointDofs(int i) const {
  switch (body(i).joint) {
    case JointType::revolute: return 1;
    case JointType::fixed: return 0;
    case JointType::freeFlyer: return 6;
  }
  return 0;
}

int KinematicTree::addBody(TreeBody b) {
  auto fail = [&](const std::string& why) {
    throw InvalidInputError("kinematic tree: body '" + b.name + "': " + why);
  };
  if (b.parent < -1 || b.parent >= bodyCount()) fail("parent index out of range");
  if (findBody(b.name) >= 0) fail("duplicate body name");
  if (b.joint == JointType::freeFlyer) {
    if (b.parent != -1) fail("a free-flyer joint must connect the body to the world");
    if (!b.jointOrigin.isZero() || !b.jointRotation.isIdentity()) fail("a free-flyer joint has no placement");
  }
  if (b.joint == JointType::revolute) {
    const double n = b.axis.norm();
    if (!(std::abs(n - 1.0) < 1e-9)) fail("revolute axis must be a unit vector");
    b.axis /= n;
  }
  if (!b.jointOrigin.allFinite() || !b.jointRotation.allFinite() ||
      (b.jointRotation.transpose() * b.jointRotation - Eigen::Matrix3d::Identity()).norm() > 1e-9)
    fail("joint placement must be finite with a rotation matrix");
  validateInertia(b.name, b.inertia);
  b.qIndex = b.vIndex = -1;
  int axis = -1;
  for (int k = 0; k < 3 && b.joint == JointType::revolute; ++k)
    if (b.axis == Eigen::Vector3d::Unit(k)) axis = k;
  axisIndex_.push_back(axis);
  jointRotated_.push_back(b.jointRotation == Eigen::Matrix3d::Identity() ? 0 : 1);
  spatialInertia_.push_back(SpatialInertia::fromCom(b.inertia.mass, b.inertia.com, b.inertia.inertia));
  bodies_.push_back(std::move(b));
  const int i = bodyCount() - 1;
  const int dofs = jointDofs(i);
  if (dofs > 0) {
    bodies_.back().qIndex = nq_;
    bodies_.back().vIndex = nv_;
    nq_ += dofs == 6 ? 7 : 1;
    nv_ += dofs;
  }
  return i;
}

void KinematicTree::setInertia(int i, const BodyInertia& inertia) {
  validateInertia(body(i).name, inertia);
  bodies_[static_cast<std::size_t>(i)].inertia = inertia;
  spatialInertia_[static_cast<std::size_t>(i)] = SpatialInertia::fromCom(inertia.mass, inertia.com, inertia.inertia);
}

int KinematicTree::findBody(const std::string& name) const {
  for (int i = 0; i < bodyCount(); ++i)
    if (bodies_[static_cast<std::size_t>(i)].name == name) return i;
  return -1;
}

int KinematicTree::findJoint(const std::string& jointName) const {
  for (int i = 0; i < bodyCount(); ++i)
    if (bodies_[static_cast<std::size_t>(i)].jointName == jointName) return i;
  return -1;
}

double KinematicTree::totalMass() const {
  double m = 0.0;
  for (const auto& b : bodies_) m += b.inertia.mass;
  return m;
}

Eigen::VectorXd KinematicTree::neutralConfiguration() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq_);
  for (const auto& b : bodies_)
    if (b.joint == JointType::freeFlyer) q[b.qIndex] = 1.0;
  return q;
}

TreeData::TreeData(const KinematicTree& model) {
  const auto n = static_cast<std::size_t>(model.bodyCount());
  R.assign(n, Eigen::Matrix3d::Identity());
  p.assign(n, Eigen::Vector3d::Zero());
  com.assign(n, Eigen::Vector3d::Zero());
  S.assign(n, Matrix6d::Zero());
  V.assign(n, Vector6d::Zero());
  A.assign(n, Vector6d::Zero());
  Xup.assign(n, SpatialTransform{});
  v.assign(n, Vector6d::Zero());
  a.assign(n, Vector6d::Zero());
  f.assign(n, Vector6d::Zero());
  Ic.assign(n, SpatialInertia{});
  Sw.assign(n, Vector6d::Zero());
  IA.assign(n, ArticulatedInertia::of(SpatialInertia{}));
  c.assign(n, Vector6d::Zero());
  U.assign(n, Vector6d::Zero());
  u = Eigen::VectorXd::Zero(model.nv());
  Dinv = Eigen::VectorXd::Zero(model.nv());
  tau = Eigen::VectorXd::Zero(model.nv());
  zeroAcceleration = Eigen::VectorXd::Zero(model.nv());
  M = Eigen::MatrixXd::Zero(model.nv(), model.nv());
  ddq = Eigen::VectorXd::Zero(model.nv());
}

}  // namespace mechsim::core
