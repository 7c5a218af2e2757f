#pragma once
// Point Jacobian of a body: [ω; v_P] = J(q) v for a point P fixed on body b (world-aligned, P given
// in world coordinates). Columns of joints not on the path from the root to b are zero.
#include "mechsim/core/kinematic_tree.hpp"

namespace mechsim::core {

// After forwardKinematics(q). J is resized to 6 × nv.
void pointJacobian(const KinematicTree& model, const TreeData& data, int body, const Eigen::Vector3d& point,
                   Eigen::MatrixXd& J);

}  // namespace mechsim::core
