#pragma once
// KinematicTree: the immutable description of a tree of rigid bodies (Pinocchio's Model), and
// TreeData, the scratch space the algorithms write into (Pinocchio's Data). One model, any number
// of data objects (one per thread).
//
// Bodies are stored in the order they are added; a parent always precedes its children. Joints:
//   revolute   1 position, 1 velocity: rotation about a unit axis fixed in the joint frame
//   fixed      no coordinate (a weld; its body still carries mass)
//   freeFlyer  root only: q = (qw, qx, qy, qz, x, y, z) (scalar-first unit quaternion of the body
//              frame, then the position of its origin, both in the world frame); v = (ω, v_origin),
//              world-frame angular velocity and world velocity of the body origin. Rotations are
//              always computed from the normalised quaternion.
// Body frame = joint frame after the joint motion; joint frame = parent frame translated by
// jointOrigin and rotated by jointRotation (both constant, in the parent frame).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mechsim/core/articulated_inertia.hpp"
#include "mechsim/core/spatial.hpp"
#include "mechsim/core/spatial_inertia.hpp"
#include "mechsim/core/spatial_transform.hpp"

namespace mechsim::core {

enum class JointType { revolute, fixed, freeFlyer };

struct BodyInertia {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          // in the body frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();      // about the CoM, body axes
};

struct TreeBody {
  // The topology first: CRBA walks parent, joint and vIndex of every ancestor, one cache line.
  int parent = -1;  // -1: the world
  JointType joint = JointType::revolute;
  // Filled by addBody: first index of this joint's coordinates in q and in v (-1 if none).
  int qIndex = -1, vIndex = -1;
  std::string name;
  std::string jointName;
  Eigen::Vector3d jointOrigin = Eigen::Vector3d::Zero();
  Eigen::Matrix3d jointRotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // revolute only, unit, joint frame
  BodyInertia inertia;
};

class KinematicTree {
 public:
  KinematicTree() = default;
  explicit KinematicTree(const Eigen::Vector3d& gravity) : gravity_(gravity) {}

  // Appends a body; validates parent, axis, mass and inertia (InvalidInputError naming the body).
  // Returns the body index.
  int addBody(TreeBody body);
  // Replaces the mass properties of a body (same validation).
  void setInertia(int body, const BodyInertia& inertia);
  void setGravity(const Eigen::Vector3d& g) { gravity_ = g; }

  int bodyCount() const noexcept { return static_cast<int>(bodies_.size()); }
  int nq() const noexcept { return nq_; }
  int nv() const noexcept { return nv_; }
  const TreeBody& body(int i) const { return bodies_[static_cast<std::size_t>(i)]; }
  const std::vector<TreeBody>& bodies() const noexcept { return bodies_; }
  const Eigen::Vector3d& gravity() const noexcept { return gravity_; }
  // Number of velocity coordinates of body i's joint (0, 1 or 6).
  int jointDofs(int i) const;
  // Index of the body with this name / joint name, or -1.
  int findBody(const std::string& name) const;
  int findJoint(const std::string& jointName) const;
  double totalMass() const;
  // Neutral configuration: unit quaternion, zero angles.
  Eigen::VectorXd neutralConfiguration() const;

  // Constants of the body-frame algorithms, kept up to date by addBody and setInertia: the body's
  // spatial inertia about its origin in body coordinates, and for a revolute joint the index k of
  // its axis if that is the unit vector e_k (−1 otherwise), which selects the specialised kernels.
  const SpatialInertia& spatialInertia(int i) const { return spatialInertia_[static_cast<std::size_t>(i)]; }
  int axisIndex(int i) const { return axisIndex_[static_cast<std::size_t>(i)]; }
  // Whether jointRotation differs from the identity.
  bool jointRotated(int i) const { return jointRotated_[static_cast<std::size_t>(i)] != 0; }

 private:
  std::vector<TreeBody> bodies_;
  std::vector<SpatialInertia> spatialInertia_;
  std::vector<int> axisIndex_;
  std::vector<char> jointRotated_;
  Eigen::Vector3d gravity_{0.0, 0.0, -9.81};
  int nq_ = 0, nv_ = 0;
};

// Scratch space, sized once for a model.
struct TreeData {
  explicit TreeData(const KinematicTree& model);

  // World frame (see spatial.hpp), written by forwardKinematics; rnea, crba and aba write only R
  // and p, and only where they need them (crba always, the others with external forces).
  std::vector<Eigen::Matrix3d> R;      // body orientation
  std::vector<Eigen::Vector3d> p;      // body origin
  std::vector<Eigen::Vector3d> com;    // body CoM
  std::vector<Matrix6d> S;             // motion subspace (first jointDofs columns used)
  std::vector<Vector6d> V, A;          // spatial velocity and acceleration (true, gravity excluded)

  // Body frames (Featherstone's notation; each body's quantities in its own coordinates, about its
  // origin), written by rnea, crba and aba.
  std::vector<SpatialTransform> Xup;   // ^iX_λ(i): parent (or world) coordinates → body i
  std::vector<Vector6d> v, a;          // velocity; acceleration with gravity as a base acceleration
  std::vector<Vector6d> f;             // rnea: force the joint transmits into the body; aba: pA
  std::vector<SpatialInertia> Ic;      // crba: composite inertias
  std::vector<Vector6d> Sw;            // crba: revolute motion subspace in world coordinates
  std::vector<ArticulatedInertia> IA;  // aba: articulated-body inertias
  std::vector<Vector6d> c, U;          // aba: velocity product v × S q̇, U = IA S (revolute)
  Eigen::VectorXd u, Dinv;             // aba: τ − Sᵀ pA and 1 / (Sᵀ U) per revolute coordinate
  Eigen::VectorXd tau;                 // RNEA result (nv)
  Eigen::VectorXd zeroAcceleration;        // nv zeros, so nonLinearEffects needs no allocation
  Eigen::MatrixXd M;                   // CRBA result (nv × nv)
  Eigen::VectorXd ddq;                 // ABA result (nv)
};

}  // namespace mechsim::core
