#pragma once
// Projection of a drifted state back onto the constraint manifold before an integrator restarts
// from it: q onto Φ(q) = 0 by Gauss–Newton steps of least norm, Δq = −Φ_qᵀ (Φ_q Φ_qᵀ)⁻¹ Φ(q), then v
// onto J(q) v = 0, v ← v − Jᵀ (J Jᵀ)⁻¹ J v. An integrated state drifts by the integrator's error
// (1e-9 m after seconds of rus6 at rtol 1e-8); a restart computes v̇ and λ for the constraints as
// they are, so without this it would start from an inconsistent point.
#include <Eigen/Core>

#include "mechsim/core/ggl_dae.hpp"

namespace mechsim::core {

// Projects q and v of `system` in place; q's coordinates that Φ does not involve are not moved. Stops
// when |Φ| no longer decreases or after a few steps (the drift is small: one step leaves an error of
// its square). Throws InvalidInputError on wrong sizes and SingularityError where Φ_q or J loses rank.
void projectOntoConstraints(const ConstrainedSystem& system, Eigen::VectorXd& q, Eigen::VectorXd& v);

}  // namespace mechsim::core
