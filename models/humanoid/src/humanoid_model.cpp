#include "mechsim/humanoid/humanoid_model.hpp"

#include <cmath>

namespace mechsim::humanoid {

namespace {

using Eigen::Vector3d;

struct Builder {
  const HumanoidParameters& p;
  core::KinematicTree& tree;
  std::vector<std::string>& jointNames;

  // Adds body `name` below `parent` with the joint `joint` about the unit axis; com is the
  // thesis midpoint rule unless the parameters give it explicitly.
  int add(const std::string& name, int parent, const std::string& joint, const Vector3d& axis,
          const Vector3d& origin, const Vector3d& midpointCom) {
    const int i = tree.bodyCount();
    const BodyParameters& b = p.bodies[static_cast<std::size_t>(i)];
    core::TreeBody body;
    body.name = name;
    body.parent = parent;
    body.joint = core::JointType::revolute;
    body.jointName = joint;
    body.axis = axis;
    body.jointOrigin = origin;
    body.inertia.mass = b.mass;
    body.inertia.com = b.comGiven ? b.com : midpointCom;
    body.inertia.inertia = b.inertia;
    jointNames.push_back(joint);
    return tree.addBody(body);
  }
};

}  // namespace

HumanoidModel::HumanoidModel(HumanoidParameters parameters)
    : parameters_(std::move(parameters)), tree_(Vector3d(0.0, 0.0, -parameters_.gravity)) {
  const HumanoidParameters& p = parameters_;
  const Vector3d X = Vector3d::UnitX(), Y = Vector3d::UnitY(), Z = Vector3d::UnitZ();
  {
    core::TreeBody pelvis;
    pelvis.name = "pelvis";
    pelvis.joint = core::JointType::freeFlyer;
    pelvis.inertia.mass = p.bodies[0].mass;
    pelvis.inertia.com = p.bodies[0].comGiven ? p.bodies[0].com : Vector3d(0.0, 0.0, -p.z10);  // point c [A]
    pelvis.inertia.inertia = p.bodies[0].inertia;
    tree_.addBody(pelvis);
  }
  Builder b{p, tree_, jointNames_};
  for (Side side : {Side::left, Side::right}) {
    const double s = sideSign(side);
    const std::string n = sideName(side);
    LegBodies& leg = legs_[static_cast<std::size_t>(side)];
    leg.v0 = 6 + 7 * static_cast<int>(side);
    leg.hipLink = b.add(n + ".hip_link", 0, n + ".hip_pitch", Y, {0, s * p.y21, 0}, {0, s * p.y43 / 2, 0});
    leg.thigh = b.add(n + ".thigh", leg.hipLink, n + ".hip_roll", X, {0, s * p.y43, 0}, {0, 0, -p.z65 / 2});
    leg.shank = b.add(n + ".shank", leg.thigh, n + ".knee", Y, {0, 0, -p.z65}, {0, 0, -p.z87 / 2});
    leg.ankleGhost = b.add(n + ".ankle_ghost", leg.shank, n + ".ankle_pitch", Y, {0, 0, -p.z87}, {0, 0, 0});
    leg.ankle = b.add(n + ".ankle", leg.ankleGhost, n + ".ankle_roll", X, {0, 0, 0}, {0, 0, -p.z1110 / 2});
    leg.foot = b.add(n + ".foot", leg.ankle, n + ".ankle_yaw", Z, {0, 0, -p.z1110}, {p.x1413 / 2, 0, -p.z1312 / 2});
    leg.toes = b.add(n + ".toes", leg.foot, n + ".toe", Y, {p.x1413, 0, -p.z1312}, {p.xgp, 0, 0});
  }
  const int lower = b.add("torso_lower", 0, "trunk.yaw", Z, {0, 0, p.up_z10}, {0, 0, p.up_z32 / 2});
  const int upper = b.add("torso_upper", lower, "trunk.roll", X, {0, 0, p.up_z32}, {0, 0, p.up_z54 / 2});
  for (Side side : {Side::left, Side::right}) {
    const double s = sideSign(side);
    const std::string n = sideName(side);
    const int link = b.add(n + ".shoulder_link", upper, n + ".shoulder_pitch", Y, {0, s * p.up_x65, p.up_z54},
                           {0, s * p.up_x87 / 2, 0});
    const int arm = b.add(n + ".upper_arm", link, n + ".shoulder_roll", X, {0, s * p.up_x87, 0}, {0, 0, -p.up_z109 / 2});
    b.add(n + ".forearm", arm, n + ".elbow", Y, {0, 0, -p.up_z109}, {0, 0, -p.up_y1211 / 2});
  }
}

Eigen::Vector3d HumanoidModel::hipOffset(Side s) const {
  return {0.0, sideSign(s) * (parameters_.y21 + parameters_.y43), 0.0};
}

Eigen::Vector3d HumanoidModel::soleOffset() const { return {0.0, 0.0, -(parameters_.z1110 + parameters_.z1312)}; }

Eigen::Vector3d HumanoidModel::toeCgOffset(Side s) const {
  const double c = std::cos(toeLockValue(s)), sn = std::sin(toeLockValue(s));
  // A → toe joint (in Q_12), then x_gp along the toes frame x = Q_y(θ_lock) e_x.
  return Eigen::Vector3d(parameters_.x1413, 0.0, -(parameters_.z1110 + parameters_.z1312)) +
         parameters_.xgp * Eigen::Vector3d(c, 0.0, -sn);
}

double HumanoidModel::toeLockValue(Side s) const {
  return s == Side::left ? parameters_.leftToeLockValue : parameters_.rightToeLockValue;
}

bool HumanoidModel::toeLocked(Side s) const {
  return s == Side::left ? parameters_.leftToeLocked : parameters_.rightToeLocked;
}

LegPoints legPoints(const HumanoidModel& model, const core::TreeData& d, Side s) {
  const LegBodies& leg = model.leg(s);
  auto k = [](int i) { return static_cast<std::size_t>(i); };
  LegPoints pts;
  pts.hip = d.p[k(leg.thigh)];
  pts.knee = d.p[k(leg.shank)];
  pts.ankle = d.p[k(leg.ankleGhost)];
  pts.sole = pts.ankle + d.R[k(leg.foot)] * model.soleOffset();
  pts.toeCg = d.com[k(leg.toes)];
  return pts;
}

}  // namespace mechsim::humanoid
