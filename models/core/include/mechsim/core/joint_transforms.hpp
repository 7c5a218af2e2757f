#pragma once
// The first pass shared by the body-frame algorithms (rnea, crba, aba): every joint's transform
// ^iX_λ(i)(q) = X_J(q) X_T (Featherstone's jcalc and tree transform, RBDA §4.1) into data.Xup.
#include "mechsim/core/kinematic_tree.hpp"

namespace mechsim::core {

// With worldPoses, also the world poses data.R and data.p (as forwardKinematics(q) gives them).
void jointTransforms(const KinematicTree& model, TreeData& data, const Eigen::VectorXd& q, bool worldPoses);

}  // namespace mechsim::core
