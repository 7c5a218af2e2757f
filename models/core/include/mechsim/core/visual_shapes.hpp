#pragma once
// Building blocks of a Mechanism's visual description (interfaces/mechsim/mechanism.hpp): poses from
// rotation matrices and back, and the shapes the mechanisms draw, placed by points of their body
// frame (a rod between two joint centres, a disc about an axis) rather than by hand-made quaternions.
#include <Eigen/Core>
#include <cstdint>

#include "mechsim/mechanism.hpp"

namespace mechsim::core {

// One palette for every mechanism, so that a replay reads the same whichever is drawn.
inline constexpr std::uint32_t kGroundColour = 0x8a8f98;    // fixed to the world
inline constexpr std::uint32_t kActuatedColour = 0xe07b39;  // links driven by a motor
inline constexpr std::uint32_t kLinkColour = 0x4a90d9;      // passive links
inline constexpr std::uint32_t kJointColour = 0x2d3a4a;     // joint centres
inline constexpr std::uint32_t kEndEffectorColour = 0x3aa856;  // platform, pelvis, slider

BodyPose poseOf(const Eigen::Matrix3d& R, const Eigen::Vector3d& p);
Eigen::Matrix3d rotationOf(const BodyPose& pose);
// The point with coordinates x in the pose's frame, in the enclosing frame.
Eigen::Vector3d pointOf(const BodyPose& pose, const Eigen::Vector3d& x);

// A capsule of the radius whose axis runs from a to b (body-frame points, a ≠ b).
Shape rod(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, std::uint32_t colour);
// A cylinder of the radius and thickness centred at c with its axis along `axis` (body frame).
Shape disc(const Eigen::Vector3d& c, const Eigen::Vector3d& axis, double radius, double thickness,
           std::uint32_t colour);
Shape sphere(const Eigen::Vector3d& c, double radius, std::uint32_t colour);
// An axis-aligned box of the edge lengths centred at c.
Shape box(const Eigen::Vector3d& c, const Eigen::Vector3d& edges, std::uint32_t colour);

}  // namespace mechsim::core
