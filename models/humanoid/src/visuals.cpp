#include "mechsim/humanoid/visuals.hpp"

#include "mechsim/core/error.hpp"
#include "mechsim/core/tree_kinematics.hpp"
#include "mechsim/core/visual_shapes.hpp"

namespace mechsim::humanoid {

namespace {

constexpr double kBone = 0.025;  // bone radius (m): thin enough to show crossing legs

// The sole boxes of one leg: the foot from the heel to the toe joint, the toes from there to the tip,
// both z1312 high with the sole rectangle's width (humanoid.md §6.4).
void addSoles(const HumanoidModel& model, Side s, VisualDescription& v) {
  const HumanoidParameters& p = model.parameters();
  const LegBodies& leg = model.leg(s);
  const double width = 2 * p.soleHalfWidth, toeLength = p.soleToe - p.x1413;
  auto& foot = v.bodies[static_cast<std::size_t>(leg.foot)].shapes;
  foot.push_back(core::box({(p.x1413 - p.soleHeel) / 2, 0, -p.z1312 / 2}, {p.x1413 + p.soleHeel, width, p.z1312},
                           core::kActuatedColour));
  foot.back().sole = true;
  if (toeLength > 0) {
    auto& toes = v.bodies[static_cast<std::size_t>(leg.toes)].shapes;
    toes.push_back(core::box({toeLength / 2, 0, p.z1312 / 2}, {toeLength, width, p.z1312}, core::kActuatedColour));
    toes.back().sole = true;
  }
}

}  // namespace

VisualDescription visuals(const HumanoidModel& model) {
  const core::KinematicTree& tree = model.tree();
  const HumanoidParameters& p = model.parameters();
  VisualDescription v;
  for (const core::TreeBody& b : tree.bodies())
    v.bodies.push_back({b.name, b.parent < 0 ? "world" : tree.body(b.parent).name, {}});
  for (const core::TreeBody& b : tree.bodies()) {
    if (b.parent < 0) continue;
    auto& shapes = v.bodies[static_cast<std::size_t>(b.parent)].shapes;
    if (b.jointOrigin.norm() > kBone) shapes.push_back(core::rod(Eigen::Vector3d::Zero(), b.jointOrigin, kBone, core::kLinkColour));
    if (b.joint == core::JointType::revolute && b.jointOrigin.norm() > 0)
      shapes.push_back(core::sphere(b.jointOrigin, 1.4 * kBone, core::kJointColour));
  }
  const auto shapesOf = [&](const char* name) -> std::vector<Shape>& {
    return v.bodies[static_cast<std::size_t>(tree.findBody(name))].shapes;
  };
  const double hipWidth = 2 * (p.y21 + p.y43);
  shapesOf("pelvis").push_back(core::box({0, 0, p.up_z10 / 4}, {0.12, hipWidth, p.up_z10 / 2}, core::kEndEffectorColour));
  shapesOf("torso_upper").push_back(core::box({0, 0, p.up_z54 / 2}, {0.12, 2 * p.up_x65, p.up_z54}, core::kLinkColour));
  shapesOf("torso_upper").push_back(core::sphere({0, 0, p.up_z54 + 0.12}, 0.09, core::kEndEffectorColour));
  for (const char* forearm : {"left.forearm", "right.forearm"}) {
    shapesOf(forearm).push_back(core::rod(Eigen::Vector3d::Zero(), {0, 0, -p.up_y1211}, kBone, core::kLinkColour));
    shapesOf(forearm).push_back(core::sphere({0, 0, -p.up_y1211}, 1.6 * kBone, core::kJointColour));
  }
  addSoles(model, Side::left, v);
  addSoles(model, Side::right, v);
  return v;
}

void bodyPoses(const HumanoidModel& model, core::TreeData& data, const Eigen::VectorXd& q, std::vector<BodyPose>& poses) {
  if (q.size() != kNq || !q.allFinite())
    throw core::InvalidInputError("humanoid: body poses need 29 finite joint positions, got " + std::to_string(q.size()));
  core::forwardKinematics(model.tree(), data, q);
  poses.clear();
  for (int i = 0; i < model.tree().bodyCount(); ++i)
    poses.push_back(core::poseOf(data.R[static_cast<std::size_t>(i)], data.p[static_cast<std::size_t>(i)]));
}

}  // namespace mechsim::humanoid
