#pragma once
// Composite-rigid-body algorithm (Featherstone, RBDA §6.2, in ground coordinates): the joint-space
// mass matrix M(q), symmetric positive definite, kinetic energy ½ vᵀ M v.
#include "mechsim/core/kinematic_tree.hpp"

namespace mechsim::core {

// Returns data.M (both triangles filled).
const Eigen::MatrixXd& crba(const KinematicTree& model, TreeData& data, const Eigen::VectorXd& q);

}  // namespace mechsim::core
