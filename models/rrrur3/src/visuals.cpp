#include "mechsim/rrrur3/visuals.hpp"

#include <algorithm>
#include <sstream>

#include "mechsim/core/error.hpp"
#include "mechsim/core/visual_shapes.hpp"
#include "mechsim/rrrur3/closed_loop.hpp"

namespace mechsim::rrrur3 {

namespace {

const char* kChainBodies[] = {"link1", "link2", "link3", "cross", "link4"};

std::string bodyName(int c, int b) { return "chain" + std::to_string(c + 1) + "." + kChainBodies[b]; }

}  // namespace

VisualDescription visuals(const Model& model) {
  using core::rod;
  using core::sphere;
  const Eigen::Vector3d o = Eigen::Vector3d::Zero(), y = Eigen::Vector3d::UnitY();
  VisualDescription v;
  double reach = 0;
  for (const ChainGeometry& g : model.chain) reach = std::max(reach, g.O4.head<2>().norm());
  const double r0 = model.parameters.chain[0].linkRadius;
  VisualBody base{"base", "world", {core::disc({0, 0, -r0}, Eigen::Vector3d::UnitZ(), 1.2 * reach, r0, core::kGroundColour)}};
  for (const ChainGeometry& g : model.chain) {
    base.shapes.push_back(core::disc(g.O4, g.R4.col(2), 2.5 * r0, 3 * r0, core::kJointColour));  // base joint θ54
    const Eigen::Vector3d foot(g.O4.x(), g.O4.y(), 0.0);
    if ((g.O4 - foot).norm() > 2 * r0) base.shapes.push_back(rod(foot, g.O4, r0, core::kGroundColour));
  }
  v.bodies.push_back(base);
  for (int c = 0; c < kChains; ++c) {
    const ChainGeometry& g = model.chain[c];
    const double r = model.parameters.chain[c].linkRadius;
    // Joints θ76 and θ98 are driven: links 2 and 3 carry the actuated colour.
    v.bodies.push_back({bodyName(c, 0), "base", {rod(o, g.h65 * y, r, core::kLinkColour)}});
    v.bodies.push_back({bodyName(c, 1), bodyName(c, 0),
                        {rod(o, g.h87 * y, r, core::kActuatedColour), sphere(o, 1.6 * r, core::kJointColour)}});
    v.bodies.push_back({bodyName(c, 2), bodyName(c, 1),
                        {rod(o, g.h109 * y, r, core::kActuatedColour), sphere(o, 1.6 * r, core::kJointColour)}});
    v.bodies.push_back({bodyName(c, 3), bodyName(c, 2), {sphere(o, 2.0 * r, core::kJointColour)}});
    v.bodies.push_back({bodyName(c, 4), bodyName(c, 3),
                        {rod(o, g.h1312 * y, r, core::kLinkColour), sphere(g.h1312 * y, 1.6 * r, core::kJointColour)}});
  }
  // The plate as the triangle of its three joints o1413 (frame 17), the trocar along z17 through P.
  VisualBody platform{"platform", bodyName(0, 4), {}};
  for (int c = 0; c < kChains; ++c) {
    const Eigen::Vector3d& a = model.chain[c].r;
    platform.shapes.push_back(rod(a, model.chain[(c + 1) % kChains].r, r0, core::kEndEffectorColour));
    platform.shapes.push_back(rod(o, a, 0.7 * r0, core::kEndEffectorColour));
  }
  const double shaft = 2.0 * model.chain[0].h1514;
  platform.shapes.push_back(rod({0, 0, -shaft}, {0, 0, shaft}, 1.2 * r0, core::kJointColour));
  platform.shapes.push_back(sphere(o, 2.0 * r0, core::kEndEffectorColour));
  v.bodies.push_back(platform);
  v.traced = v.bodies.size() - 1;
  return v;
}

void bodyPoses(const Model& model, const JointVector& q, std::vector<BodyPose>& poses) {
  const std::array<ChainFrames, kChains> f = allFrames(model, q);
  poses.assign(1, BodyPose{});
  for (int c = 0; c < kChains; ++c) {
    const ChainFrames& k = f[c];
    const double gap = (k.O13 - (f[0].P + f[0].R17 * model.chain[c].r)).norm();
    if (gap > kClosureTolerance) {
      std::ostringstream os;
      os << "rrrur3: joint positions not assembled: link 4 of chain " << c + 1 << " misses its platform joint by "
         << gap << " m (tolerance " << kClosureTolerance << " m)";
      throw core::InvalidInputError(os.str());
    }
    poses.push_back(core::poseOf(k.R5, k.O4));
    poses.push_back(core::poseOf(k.R7, k.O6));
    poses.push_back(core::poseOf(k.R9, k.O8));
    poses.push_back(core::poseOf(k.R11, k.O10));
    poses.push_back(core::poseOf(k.R12, k.O10));
  }
  poses.push_back(core::poseOf(f[0].R17, f[0].P));
}

}  // namespace mechsim::rrrur3
