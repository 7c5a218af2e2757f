#pragma once
// Articulated-body algorithm (Featherstone, RBDA §7.3, in body coordinates): forward dynamics
//   q̈ = M(q)⁻¹ (τ − h(q, v) + Σ J_kᵀ f_ext,k)
// in O(n), without forming M. Same result as forwardDynamics (CRBA + Cholesky) to round-off; it
// needs every joint's articulated inertia Sᵀ IA S to be invertible (true whenever M is positive
// definite and no massless body ends a branch).
#include "mechsim/core/kinematic_tree.hpp"

namespace mechsim::core {

// fext: optional spatial forces (about O, world; spatialForceAt builds them) applied to each body.
// Returns data.ddq.
const Eigen::VectorXd& aba(const KinematicTree& model, TreeData& data, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& v, const Eigen::VectorXd& tau,
                           const std::vector<Vector6d>* fext = nullptr);

}  // namespace mechsim::core
