#pragma once
// How near a configuration is to a singular pose, for the message of a simulation that fails there
// (IDA cannot follow the platform when a leg can no longer move its S centre in some direction):
//   - per leg, the smallest singular value of its Jacobian dS/d(θ5, θ7, θ8) (rus6.md §5.4), in m:
//     0 at a serial singularity of the leg, such as a crank at its dead centre at the edge of the
//     workspace or the U joint's gimbal;
//   - the parallel singularity measure σ_min(J_x) of the rod lines (0 when they are dependent).
#include <string>

#include "mechsim/rus6/inverse_kinematics.hpp"

namespace mechsim::rus6 {

// σ_min of leg i's Jacobian (0-based i), in m.
double legSingularityMeasure(const IkSolution& ik, int i);

// E.g. "leg 3 is nearest a singular pose: the smallest singular value of its Jacobian dS/dtheta is
// 0.0119 m (the other legs at least 0.0798 m; 0 where the leg cannot move its S centre in some
// direction); sigma_min(J_x) = 0.0557 (0 at a parallel singularity)".
std::string singularityReport(const IkSolution& ik);

}  // namespace mechsim::rus6
