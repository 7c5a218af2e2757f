#include "visuals.hpp"

#include <cmath>
#include <sstream>

#include "mechsim/core/error.hpp"
#include "mechsim/core/rotations.hpp"
#include "mechsim/core/visual_shapes.hpp"

namespace slider_crank {

namespace mc = mechsim::core;

namespace {

// The frame at (x, 0, z) turned by `angle` from +x towards +z.
mechsim::BodyPose inPlane(double angle, double x, double z) { return mc::poseOf(mc::Ry(-angle), {x, 0.0, z}); }

}  // namespace

mechsim::VisualDescription visuals(const Parameters& p) {
  const double a = p.crankLength, b = p.rodLength, r = 0.06 * a;
  const Eigen::Vector3d o = Eigen::Vector3d::Zero(), y = Eigen::Vector3d::UnitY();
  mechsim::VisualDescription v;
  // The rail spans the slider's reach (b − a, a + b), below the pin line.
  v.bodies.push_back({"base", "world",
                      {mc::disc(o, y, 2 * r, 3 * r, mc::kJointColour),
                       mc::box({b, 0, -2.5 * r}, {2 * a + 2 * r, 4 * r, r}, mc::kGroundColour)}});
  v.bodies.push_back({"crank", "base", {mc::rod(o, {a, 0, 0}, r, mc::kActuatedColour)}});
  v.bodies.push_back({"rod", "crank", {mc::rod(o, {b, 0, 0}, 0.8 * r, mc::kLinkColour), mc::disc(o, y, 1.4 * r, 2 * r, mc::kJointColour)}});
  v.bodies.push_back({"slider", "rod", {mc::box(o, {4 * r, 4 * r, 3 * r}, mc::kEndEffectorColour)}});
  v.traced = v.bodies.size() - 1;
  return v;
}

void bodyPoses(const Parameters& p, const Eigen::Vector3d& q, std::vector<mechsim::BodyPose>& poses) {
  if (!q.allFinite()) throw mc::InvalidInputError("slider-crank body poses: q is not finite");
  const double ax = p.crankLength * std::cos(q[0]), az = p.crankLength * std::sin(q[0]);
  const Eigen::Vector2d gap(ax + p.rodLength * std::cos(q[1]) - q[2], az + p.rodLength * std::sin(q[1]));
  if (gap.norm() > 1e-6) {
    std::ostringstream os;
    os << "slider-crank body poses: q not assembled: the rod end misses the slider pin by " << gap.norm() << " m";
    throw mc::InvalidInputError(os.str());
  }
  poses = {mechsim::BodyPose{}, inPlane(q[0], 0, 0), inPlane(q[1], ax, az), inPlane(0, q[2], 0)};
}

}  // namespace slider_crank
