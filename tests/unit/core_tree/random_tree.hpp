#pragma once
// Random kinematic trees for the core tree tests: a free-flyer root, branches, revolute joints
// about arbitrary axes with arbitrary placements, fixed joints and massless bodies.
#include <random>

#include <Eigen/Geometry>

#include "mechsim/core/kinematic_tree.hpp"

namespace mechsim::test {

inline Eigen::Vector3d randomVector(std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

inline Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n;  // a normalised Gaussian 4-vector is a uniform unit quaternion
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

inline core::BodyInertia randomInertia(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.1, 2.0);
  core::BodyInertia in;
  in.mass = u(rng);
  in.com = randomVector(rng, 0.3);
  const Eigen::Matrix3d Q = randomRotation(rng);
  // A solid box of random sides: always a physically valid inertia.
  const double a = 0.5 * u(rng), b = 0.5 * u(rng), c = 0.5 * u(rng);
  const Eigen::Vector3d d(b * b + c * c, a * a + c * c, a * a + b * b);
  in.inertia = Q * (in.mass / 12.0 * d).asDiagonal() * Q.transpose();
  return in;
}

// n bodies after the root; floating: free-flyer root, otherwise a revolute root.
inline core::KinematicTree randomTree(std::mt19937& rng, int n, bool floating,
                                      const Eigen::Vector3d& gravity = {0.0, 0.0, -9.81}) {
  core::KinematicTree tree(gravity);
  core::TreeBody root;
  root.name = "root";
  root.joint = floating ? core::JointType::freeFlyer : core::JointType::revolute;
  root.axis = randomVector(rng).normalized();
  root.inertia = randomInertia(rng);
  tree.addBody(root);
  for (int i = 1; i <= n; ++i) {
    core::TreeBody b;
    b.name = "b" + std::to_string(i);
    b.jointName = "j" + std::to_string(i);
    // A massless body (i % 7 == 4) always gets the next body as child, so M stays definite.
    b.parent = (i % 7 == 5) ? i - 1 : std::uniform_int_distribution<int>(0, i - 1)(rng);
    b.joint = (i % 5 == 3) ? core::JointType::fixed : core::JointType::revolute;
    b.jointOrigin = randomVector(rng, 0.5);
    b.jointRotation = randomRotation(rng);
    b.axis = randomVector(rng).normalized();
    if (i % 7 != 4 || i == n) b.inertia = randomInertia(rng);  // some massless bodies (ghosts)
    tree.addBody(b);
  }
  return tree;
}

// A random configuration: unit quaternion on a free-flyer, random angles.
inline Eigen::VectorXd randomConfiguration(const core::KinematicTree& tree, std::mt19937& rng) {
  Eigen::VectorXd q = Eigen::VectorXd::Random(tree.nq());
  for (const auto& b : tree.bodies())
    if (b.joint == core::JointType::freeFlyer)
    {
      const Eigen::Quaterniond r(randomRotation(rng));
      q.segment<4>(b.qIndex) << r.w(), r.x(), r.y(), r.z();  // scalar-first
    }
  return q;
}

}  // namespace mechsim::test
