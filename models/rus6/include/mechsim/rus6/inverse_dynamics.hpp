#pragma once
// Production inverse dynamics (rus6.md §6.3): per leg a Jacobian-transpose reduction of the crank and rod
// Newton–Euler equations (F9 = t k + h along the rod), then one 6×6 solve for the six torques from
// the platform's required wrench, then every reaction by back-substitution. Agrees with the 78×78
// thesis system (thesis_dynamics.hpp) under UMomentAxis::correct.
#include "mechsim/rus6/body_dynamics.hpp"
#include "mechsim/rus6/inverse_kinematics.hpp"
#include "mechsim/rus6/reactions.hpp"

namespace mechsim::rus6 {

// σ_min of J_x, rows [b̂ᵀ, (ρ × b̂)ᵀ] (rus6.md §5.8): zero at a parallel (type II) singularity.
double parallelSingularityMeasure(const IkSolution& ik);
// Throws SingularLegsError at a crank dead-centre and core::SingularityError ("parallel
// singularity: rod lines dependent", with σ_min) when σ_min(J_x) < ε_II.
void requireDynamicallyRegular(const Model& model, const IkSolution& ik);

// `ik` must be solved to the acceleration level. Throws as requireDynamicallyRegular.
void inverseDynamics(const Model& model, const IkSolution& ik, const ToolLoad& load, DynamicsResult& result);

}  // namespace mechsim::rus6
