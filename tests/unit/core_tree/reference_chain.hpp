#pragma once
// The 30-joint reference chain, for comparing figures with other libraries: revolute
// axes cycling z, y, x; joint i at (0, 0, −0.5) in its parent's frame (joint 0 at the origin);
// bodies of 1 kg, CoM (0, 0, −0.25), inertia diag(0.02, 0.02, 0.005) about it; g = (0, 0, −9.81);
// q_i = 0.3 sin(0.7 i + 0.1), q̇_i = 0.5 cos(0.3 i), q̈_i = 0.2 sin(1.3 i + 0.5).
#include <cmath>

#include "mechsim/core/kinematic_tree.hpp"

namespace mechsim::test {

inline core::KinematicTree referenceChain(int n = 30) {
  core::KinematicTree tree(Eigen::Vector3d(0.0, 0.0, -9.81));
  const Eigen::Vector3d axes[3] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  for (int i = 0; i < n; ++i) {
    core::TreeBody b;
    b.name = "link" + std::to_string(i);
    b.jointName = "joint" + std::to_string(i);
    b.parent = i - 1;
    b.axis = axes[i % 3];
    b.jointOrigin = i == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0.0, 0.0, -0.5);
    b.inertia.mass = 1.0;
    b.inertia.com = Eigen::Vector3d(0.0, 0.0, -0.25);
    b.inertia.inertia = Eigen::Vector3d(0.02, 0.02, 0.005).asDiagonal();
    tree.addBody(b);
  }
  return tree;
}

struct ReferenceChainState {
  Eigen::VectorXd q, v, a;
};

inline ReferenceChainState referenceChainState(int n = 30) {
  ReferenceChainState s{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    s.q[i] = 0.3 * std::sin(0.7 * i + 0.1);
    s.v[i] = 0.5 * std::cos(0.3 * i);
    s.a[i] = 0.2 * std::sin(1.3 * i + 0.5);
  }
  return s;
}

}  // namespace mechsim::test
