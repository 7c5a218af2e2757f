#pragma once
// Recursive Newton–Euler inverse dynamics (Featherstone, RBDA §5.3, in body coordinates):
//   τ = M(q) a + h(q, v) − Σ J_kᵀ f_ext,k
// For a free-flyer root the first 6 entries are the base wrench [moment about the root origin;
// force] that the root joint would have to supply (zero for a physically consistent motion).
// Writes the body-frame part of data (and R, p with fext); world-frame kinematics for Jacobians,
// energies or point velocities come from forwardKinematics.
#include "mechsim/core/kinematic_tree.hpp"

namespace mechsim::core {

// fext: optional spatial forces (about O, world; spatialForceAt builds them) applied to each body.
// Returns data.tau.
const Eigen::VectorXd& rnea(const KinematicTree& model, TreeData& data, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                            const std::vector<Vector6d>* fext = nullptr);

// h(q, v) − Σ Jᵀ f_ext: rnea with a = 0 (Coriolis, centrifugal, gravity and external loads).
const Eigen::VectorXd& nonLinearEffects(const KinematicTree& model, TreeData& data, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& v, const std::vector<Vector6d>* fext = nullptr);

}  // namespace mechsim::core
