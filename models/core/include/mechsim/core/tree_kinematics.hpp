#pragma once
// Forward kinematics of a KinematicTree: body poses, motion subspaces and spatial inertias (q),
// spatial velocities (q, v) and spatial accelerations (q, v, a), all in world coordinates.
#include "mechsim/core/kinematic_tree.hpp"

namespace mechsim::core {

void forwardKinematics(const KinematicTree& model, TreeData& data, const Eigen::VectorXd& q);
void forwardKinematics(const KinematicTree& model, TreeData& data, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& v);
void forwardKinematics(const KinematicTree& model, TreeData& data, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& v, const Eigen::VectorXd& a);

// After forwardKinematics(q, v): [ω; v_P] of the point P (world) moving with body b.
Vector6d pointVelocity(const TreeData& data, int body, const Eigen::Vector3d& point);
// After forwardKinematics(q, v, a): classical [α; a_P] of the point P moving with body b (with
// a = 0 this is the velocity-product term J̇ v of pointJacobian).
Vector6d pointAcceleration(const TreeData& data, int body, const Eigen::Vector3d& point);

}  // namespace mechsim::core
