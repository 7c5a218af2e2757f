#pragma once
// Forward dynamics by the mass matrix: a = M(q)⁻¹ (τ − h(q, v) + Σ Jᵀ f_ext), CRBA + RNEA(a = 0)
// + Cholesky, O(n²)–O(n³) but exact and simple; cheap for trees of a few dozen joints. aba.hpp has
// the O(n) articulated-body algorithm, faster and (on ill-conditioned M) more accurate.
#include <Eigen/Cholesky>

#include "mechsim/core/kinematic_tree.hpp"

namespace mechsim::core {

struct ForwardDynamicsWorkspace {
  explicit ForwardDynamicsWorkspace(const KinematicTree& model);
  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::VectorXd rhs;
};

// Writes the accelerations into a (size nv).
void forwardDynamics(const KinematicTree& model, TreeData& data, ForwardDynamicsWorkspace& work,
                     const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& tau,
                     Eigen::VectorXd& a, const std::vector<Vector6d>* fext = nullptr);

}  // namespace mechsim::core
