#include "mechsim/rus6/visuals.hpp"

#include <algorithm>
#include <sstream>

#include "mechsim/core/error.hpp"
#include "mechsim/core/visual_shapes.hpp"
#include "mechsim/rus6/joint_space.hpp"

namespace mechsim::rus6 {

namespace {

std::string legName(int i, const char* body) { return "leg" + std::to_string(i + 1) + "." + body; }

}  // namespace

VisualDescription visuals(const Model& model) {
  const Parameters& p = model.parameters();
  double baseRadius = 0, platformRadius = 0, shortest = p.legs[0].d9;
  for (const LegGeometry& g : p.legs) {
    baseRadius = std::max(baseRadius, g.d3);
    platformRadius = std::max(platformRadius, g.d14);
    shortest = std::min({shortest, g.d6, g.d9});
  }
  // Link thickness scaled with the shortest link, so that a small robot is not drawn as blobs.
  const double r = 0.06 * shortest;
  VisualDescription v;
  VisualBody base{"base", "world", {core::disc({0, 0, -r}, Eigen::Vector3d::UnitZ(), 1.15 * baseRadius, r, core::kGroundColour)}};
  for (int i = 0; i < kLegs; ++i)  // the motor housing around each R axis
    base.shapes.push_back(core::disc(model.leg(i).A, model.leg(i).x4, 1.6 * r, 3 * r, core::kJointColour));
  v.bodies.push_back(base);
  for (int i = 0; i < kLegs; ++i) {
    const LegConstants& leg = model.leg(i);
    const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
    v.bodies.push_back({legName(i, "crank"), "base", {core::rod(Eigen::Vector3d::Zero(), leg.d6 * y, r, core::kActuatedColour)}});
    v.bodies.push_back({legName(i, "rod"), legName(i, "crank"),
                        {core::rod(Eigen::Vector3d::Zero(), leg.d9 * y, 0.7 * r, core::kLinkColour),
                         core::sphere(Eigen::Vector3d::Zero(), 1.3 * r, core::kJointColour),  // U joint at B
                         core::sphere(leg.d9 * y, 1.3 * r, core::kJointColour)}});             // S joint
  }
  v.bodies.push_back({"platform", legName(0, "rod"),
                      {core::disc(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.1 * platformRadius, r,
                                  core::kEndEffectorColour),
                       core::sphere(p.lf, 1.5 * r, core::kEndEffectorColour)}});  // body c, the tool
  v.traced = v.bodies.size() - 1;
  return v;
}

void bodyPoses(const Model& model, const Eigen::VectorXd& q, std::vector<BodyPose>& poses) {
  const PlatformMotion platform = platformFromJoints(model, q, {}, {});
  poses.assign(1, BodyPose{});
  for (int i = 0; i < kLegs; ++i) {
    LegKinematics k;
    setLegPosition(model, i, q.segment<3>(6 * i), k);
    const double gap = (k.S - platformPoint(model.leg(i), platform).S).norm();
    if (gap > kClosureTolerance) {
      std::ostringstream os;
      os << "rus6: joint positions not assembled: the rod of leg " << i + 1 << " misses its platform joint by "
         << gap << " m (tolerance " << kClosureTolerance << " m)";
      throw core::InvalidInputError(os.str());
    }
    poses.push_back(core::poseOf(k.Q5, k.A));
    poses.push_back(core::poseOf(k.Q8, k.B));
  }
  poses.push_back(core::poseOf(platform.Q, platform.r));
}

}  // namespace mechsim::rus6
