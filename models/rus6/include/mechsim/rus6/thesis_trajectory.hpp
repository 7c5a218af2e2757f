#pragma once
// The thesis's test motion (thesis §2.2.3, App. B; rus6.md §4.4): a straight 10-15-6 quintic from
// p_i = (0, 0, 0.3) m, β_i = 0 to p_f = (0.07, 0.15, 0.25) m, β_f = (15°, 30°, 5°) (exact degrees,
// erratum T10) in t_f = 10 s, with Z-Y-Z angle rates interpolated.
#include "mechsim/core/pose_trajectory.hpp"
#include "mechsim/rus6/platform_motion.hpp"

namespace mechsim::rus6 {

Vector6d thesisStartPose();
Vector6d thesisEndPose();
// duration = t_f (10 s in the thesis; test 13 also uses 1 s).
core::QuinticPoseTrajectory thesisTrajectory(double duration = 10.0);
// The platform motion at a trajectory point.
PlatformMotion platformMotion(const core::PoseTrajectoryPoint& point);

}  // namespace mechsim::rus6
