#pragma once
// Inertial-minus-gravity wrenches of the rus6 bodies (rus6.md §6.3 steps 1, 2, 4), shared by the
// production inverse dynamics and the forward-dynamics residual (rus6.md §7.3).
#include "mechsim/core/rigid_body.hpp"
#include "mechsim/rus6/leg_kinematics.hpp"
#include "mechsim/rus6/platform_motion.hpp"

namespace mechsim::rus6 {

// Tool loads along world −z (rus6.md §4.3): force f_t at R_p + Qp l_t and moment m_t.
struct ToolLoad {
  double force = 0, moment = 0;  // f_t (N), m_t (N·m)
};
inline ToolLoad toolLoadOf(const Parameters& p) { return {p.ft, p.mt}; }

struct LegInertialForces {
  LegCentresOfMass com;
  core::Wrench crank, rod;  // F*, M* about the own CoM, world (needs the acceleration level)
  Eigen::Vector3d Qstar;    // generalized inertial-minus-gravity forces on (θ5, θ7, θ8)
};
LegInertialForces legInertialForces(const Model& model, const LegKinematics& k);

// The wrench the legs must apply to platform + body c about R_p (world): inertial minus gravity
// minus tool loads, F* = m_p (A_p − g) + m_c (a_c − g) − F_t and M* of rus6.md §6.3 step 4.
core::Wrench platformRequiredWrench(const Model& model, const PlatformMotion& m, const ToolLoad& load);

// Power of the tool loads F_t · v_t + M_t · ω_p.
double toolPower(const Model& model, const PlatformMotion& m, const ToolLoad& load);

}  // namespace mechsim::rus6
