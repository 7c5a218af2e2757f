#pragma once
// Composite-rigid-body algorithm (Featherstone, RBDA §6.2): the joint-space mass matrix M(q),
// symmetric positive definite, kinetic energy ½ vᵀ M v. Composite inertias in body coordinates;
// each column's force Ic S goes to world coordinates once, where every ancestor's row is a dot
// product with its motion subspace. Writes data.Xup, Ic, Sw and the world poses R, p.
#include "mechsim/core/kinematic_tree.hpp"

namespace mechsim::core {

// Returns data.M (both triangles filled).
const Eigen::MatrixXd& crba(const KinematicTree& model, TreeData& data, const Eigen::VectorXd& q);

}  // namespace mechsim::core
