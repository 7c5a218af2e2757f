// The parallel-robot plants (rus6.plant, rrrur3.plant), made by the real plugins, offer the same
// task-space ports, so that a controller written for one connects to the other: pose (x, y, z in m,
// Z-Y-Z angles in rad), position, quaternion (scalar first), linear_velocity and angular_velocity
// (world frame), of equal widths and units. At each plant's start the pose's Z-Y-Z angles and the
// quaternion give the same rotation, built here from Eigen's AngleAxis (independent of the plants'
// own core::zyzToMatrix), to 1e-12.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "host_test_support.hpp"
#include "mechsim/host/plugin_loader.hpp"
#include "mechsim/host/variable_lookup.hpp"

namespace mechsim::host::test {
namespace {

const char* kTaskSpacePorts[] = {"pose", "position", "quaternion", "linear_velocity", "angular_velocity"};

const Port* findPort(const ComponentInfo& info, const std::string& name) {
  for (const auto& p : info.ports)
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<double> portValues(Component& c, const std::string& port) {
  const Port* p = findPort(c.info(), port);
  std::vector<double> values(p->elements.size());
  EXPECT_EQ(c.getReal(p->elements.data(), p->elements.size(), values.data()), Status::ok) << c.lastMessage();
  return values;
}

TEST(TaskSpacePorts, Rus6AndRrrur3PlantsOfferTheSamePorts) {
  const PluginRegistry plugins(PluginRegistry::defaultSearchPath());
  const std::shared_ptr<Component> rus6 = plugins.createComponent("rus6.plant");
  const std::shared_ptr<Component> rrrur3 = plugins.createComponent("rrrur3.plant");
  for (const char* name : kTaskSpacePorts) {
    const Port* a = findPort(rus6->info(), name);
    const Port* b = findPort(rrrur3->info(), name);
    ASSERT_NE(a, nullptr) << "rus6.plant has no port " << name;
    ASSERT_NE(b, nullptr) << "rrrur3.plant has no port " << name;
    EXPECT_EQ(a->causality, Causality::output) << name;
    EXPECT_EQ(b->causality, Causality::output) << name;
    ASSERT_EQ(a->elements.size(), b->elements.size()) << name;
    for (std::size_t k = 0; k < a->elements.size(); ++k)
      EXPECT_EQ(findVariable(rus6->info(), a->elements[k])->unit, findVariable(rrrur3->info(), b->elements[k])->unit)
          << name << "[" << k << "]";
  }
  for (Component* plant : {rus6.get(), rrrur3.get()}) {
    ASSERT_EQ(plant->enterInitialization(1e-8, 0.0, 1.0), Status::ok) << plant->lastMessage();
    ASSERT_EQ(plant->exitInitialization(), Status::ok) << plant->lastMessage();
    const std::vector<double> pose = portValues(*plant, "pose"), q = portValues(*plant, "quaternion");
    const Eigen::Matrix3d zyz = (Eigen::AngleAxisd(pose[3], Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(pose[4], Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(pose[5], Eigen::Vector3d::UnitZ()))
                                    .toRotationMatrix();
    const Eigen::Matrix3d fromQuaternion = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    EXPECT_LT((zyz - fromQuaternion).cwiseAbs().maxCoeff(), 1e-12) << plant->info().kind;
    const std::vector<double> position = portValues(*plant, "position");
    for (int k = 0; k < 3; ++k) EXPECT_EQ(position[k], pose[k]) << plant->info().kind;
  }
}

}  // namespace
}  // namespace mechsim::host::test
