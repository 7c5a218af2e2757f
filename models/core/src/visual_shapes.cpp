#include "mechsim/core/visual_shapes.hpp"

#include <Eigen/Geometry>

#include "mechsim/core/error.hpp"
#include "mechsim/core/rotations.hpp"

namespace mechsim::core {

namespace {

// The placement at c whose z axis points along `axis`.
BodyPose alongZ(const Eigen::Vector3d& c, const Eigen::Vector3d& axis) {
  BodyPose p;
  p.position = c;
  p.orientation = toWxyz(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis));
  return p;
}

}  // namespace

BodyPose poseOf(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  BodyPose pose;
  pose.position = p;
  pose.orientation = toWxyz(Eigen::Quaterniond(R).normalized());
  return pose;
}

Eigen::Matrix3d rotationOf(const BodyPose& pose) { return fromWxyz(pose.orientation).normalized().toRotationMatrix(); }

Eigen::Vector3d pointOf(const BodyPose& pose, const Eigen::Vector3d& x) { return pose.position + rotationOf(pose) * x; }

Shape rod(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, std::uint32_t colour) {
  const double length = (b - a).norm();
  if (!(length > 0.0)) throw InvalidInputError("rod shape: its two end points coincide");
  Shape s;
  s.kind = ShapeKind::capsule;
  s.size = {radius, radius, length};
  s.placement = alongZ((a + b) / 2, b - a);
  s.colour = colour;
  return s;
}

Shape disc(const Eigen::Vector3d& c, const Eigen::Vector3d& axis, double radius, double thickness,
           std::uint32_t colour) {
  Shape s;
  s.kind = ShapeKind::cylinder;
  s.size = {radius, radius, thickness};
  s.placement = alongZ(c, axis);
  s.colour = colour;
  return s;
}

Shape sphere(const Eigen::Vector3d& c, double radius, std::uint32_t colour) {
  Shape s;
  s.kind = ShapeKind::sphere;
  s.size = Eigen::Vector3d::Constant(radius);
  s.placement.position = c;
  s.colour = colour;
  return s;
}

Shape box(const Eigen::Vector3d& c, const Eigen::Vector3d& edges, std::uint32_t colour) {
  Shape s;
  s.kind = ShapeKind::box;
  s.size = edges;
  s.placement.position = c;
  s.colour = colour;
  return s;
}

}  // namespace mechsim::core
