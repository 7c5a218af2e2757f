#pragma once
// The platform's motion in world components: pose (R_p, Qp), twist (V_p, ω_p) and its rate
// (A_p, α_p), from the task coordinates (x, y, z, ψ, θ, φ) with Z-Y-Z angles (rus6.md §5.1).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mechsim/rus6/model.hpp"

namespace mechsim::rus6 {

struct PlatformMotion {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();   // R_p (m)
  Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();  // platform frame → world
  Eigen::Vector3d v = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega = Eigen::Vector3d::Zero(), alpha = Eigen::Vector3d::Zero();  // world
};

// Any of the three may be zero vectors (pure position or velocity problems). Throws
// InvalidInputError for non-finite input.
PlatformMotion platformMotionFromZyz(const Vector6d& pose, const Vector6d& rates, const Vector6d& accelerations);

// World point of leg i's S centre on the platform, ρ_i = S_i − R_p, and its velocity/acceleration.
struct PlatformPoint {
  Eigen::Vector3d S, rho, Sdot, Sddot;
};
PlatformPoint platformPoint(const LegConstants& leg, const PlatformMotion& m);

}  // namespace mechsim::rus6
