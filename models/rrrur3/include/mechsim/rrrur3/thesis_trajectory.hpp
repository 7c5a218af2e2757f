#pragma once
// The thesis's example motion (rrrur3.md §9, thesis §2.5, App. B): p_i = (70, 70, 140) mm →
// p_f = (−70, −70, 250) mm and (ψ, θ, φ) = (15°, 25°, 0°) → (25°, −15°, 0°) over t_f = 5 s, each
// coordinate on the 10-15-6 quintic, held with zero rates outside [0, t_f]. Task order is core's
// (x, y, z, α, β, γ) = (x, y, z, φ, θ, ψ).
#include "mechsim/core/pose_trajectory.hpp"
#include "mechsim/rrrur3/platform.hpp"

namespace mechsim::rrrur3 {

inline constexpr double kThesisDuration = 5.0;

Vector6d thesisStartPose();
Vector6d thesisEndPose();
core::QuinticPoseTrajectory thesisTrajectory();
// The platform motion of a trajectory point.
PlatformMotion platformMotion(const core::PoseTrajectoryPoint& point);

}  // namespace mechsim::rrrur3
