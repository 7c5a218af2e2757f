#include "mechsim/humanoid_plugin/humanoid_component.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "mechsim/core/error.hpp"
#include "mechsim/humanoid_plugin/parameter_table.hpp"

namespace mechsim::humanoid_plugin {

humanoid::FrameMotion toMotion(const FrameVariables& f, const std::string& what) {
  const Eigen::Quaterniond q(f.pose[0], f.pose[1], f.pose[2], f.pose[3]);
  if (!(q.norm() > 1e-6)) throw core::InvalidInputError(what + ": orientation quaternion has norm " + std::to_string(q.norm()));
  humanoid::FrameMotion m;
  m.Q = q.normalized().toRotationMatrix();
  m.position << f.pose[4], f.pose[5], f.pose[6];
  m.omega << f.twist[0], f.twist[1], f.twist[2];
  m.velocity << f.twist[3], f.twist[4], f.twist[5];
  m.alpha << f.twistRate[0], f.twistRate[1], f.twistRate[2];
  m.acceleration << f.twistRate[3], f.twistRate[4], f.twistRate[5];
  return m;
}

void fromMotion(const humanoid::FrameMotion& m, FrameVariables& f) {
  Eigen::Quaterniond q(m.Q);
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  f.pose = {q.w(), q.x(), q.y(), q.z(), m.position.x(), m.position.y(), m.position.z()};
  f.twist = {m.omega.x(), m.omega.y(), m.omega.z(), m.velocity.x(), m.velocity.y(), m.velocity.z()};
  f.twistRate = {m.alpha.x(), m.alpha.y(), m.alpha.z(), m.acceleration.x(), m.acceleration.y(), m.acceleration.z()};
}

void ContactMonitors::set(const Eigen::Vector3d& zmpPoint, bool normal, bool inside, bool friction, double margin) {
  for (int i = 0; i < 3; ++i) zmp[static_cast<std::size_t>(i)] = zmpPoint[i];
  normalPositive = normal;
  copInsideSole = inside;
  withinFriction = friction;
  holds = normal && inside && friction;
  soleMargin = std::isfinite(margin) ? margin : 0.0;
}

HumanoidComponent::HumanoidComponent(std::string kind, std::string description)
    : ComponentBase(std::move(kind), std::move(description)), parameters_(parameterTable(), parameterSets()) {}

void HumanoidComponent::declareModelParameters() {
  parameters_.declare(*this, "named parameter set (humanoid.md §6.5)");
}

humanoid::HumanoidParameters HumanoidComponent::modelParameters() const { return parameters_.resolve(*this); }

std::vector<ValueRef> HumanoidComponent::declareFrame(const std::string& prefix, const std::string& port,
                                                      Causality causality, FrameVariables& f, const std::string& what,
                                                      const std::vector<ValueRef>& dependsOn, bool withAcceleration) {
  auto add = [&](const std::string& name, double* storage, const char* unit, const std::string& description) {
    return causality == Causality::input
               ? addInput(prefix + "." + name, storage, unit, what + ": " + description)
               : addOutput(prefix + "." + name, storage, unit, what + ": " + description, sdk::dependsOn(dependsOn));
  };
  static const char* poseNames[] = {"qw", "qx", "qy", "qz", "x", "y", "z"};
  static const char* twistNames[] = {"wx", "wy", "wz", "vx", "vy", "vz"};
  std::vector<ValueRef> pose, twist, rate;
  for (int i = 0; i < 7; ++i)
    pose.push_back(add(poseNames[i], &f.pose[static_cast<std::size_t>(i)], i < 4 ? "1" : "m",
                       i < 4 ? "orientation quaternion (scalar first, world)" : "position (world)"));
  for (int i = 0; i < 6; ++i)
    twist.push_back(add(twistNames[i], &f.twist[static_cast<std::size_t>(i)], i < 3 ? "rad/s" : "m/s",
                        i < 3 ? "angular velocity (world)" : "velocity of the point (world)"));
  for (int i = 0; i < (withAcceleration ? 6 : 0); ++i)
    rate.push_back(add(std::string(twistNames[i]) + ".dot", &f.twistRate[static_cast<std::size_t>(i)],
                       i < 3 ? "rad/s2" : "m/s2", i < 3 ? "angular acceleration (world)" : "acceleration of the point (world)"));
  addPort(port, causality, pose);
  addPort(port + "_rate", causality, twist);
  if (withAcceleration) addPort(port + "_acc", causality, rate);
  std::vector<ValueRef> all = pose;
  all.insert(all.end(), twist.begin(), twist.end());
  all.insert(all.end(), rate.begin(), rate.end());
  return all;
}

void HumanoidComponent::declareContactMonitors(ContactMonitors& m, const std::string& zmpDescription,
                                               const std::string& normalDescription,
                                               const std::vector<ValueRef>& dependsOn) {
  addPort("zmp", Causality::output,
          {addOutput("zmp.x", &m.zmp[0], "m", zmpDescription, sdk::dependsOn(dependsOn)),
           addOutput("zmp.y", &m.zmp[1], "m", zmpDescription, sdk::dependsOn(dependsOn)),
           addOutput("zmp.z", &m.zmp[2], "m", zmpDescription, sdk::dependsOn(dependsOn))});
  addOutput("weld.normal_positive", &m.normalPositive, normalDescription, sdk::dependsOn(dependsOn));
  addOutput("weld.cop_inside_sole", &m.copInsideSole, "true if the ZMP lies inside the sole rectangle",
            sdk::dependsOn(dependsOn));
  addOutput("weld.sole_margin", &m.soleMargin, "m",
            "distance of the ZMP (the stance foot's centre of pressure) from the sole's nearest edge: negative "
            "outside, 0 without a normal force or a stance foot; in double support the smaller of the two feet's",
            sdk::dependsOn(dependsOn));
  addOutput("weld.within_friction", &m.withinFriction, "true if |f_t| <= contact.friction f_n",
            sdk::dependsOn(dependsOn));
  addOutput("weld.holds", &m.holds, "true if all three hold: the weld would hold in reality",
            sdk::dependsOn(dependsOn));
}

}  // namespace mechsim::humanoid_plugin
