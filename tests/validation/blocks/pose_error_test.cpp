// tracking.pose_error through its Component interface: the position error, the orientation error
// against rotations built independently (elementary rotations and Rodrigues' formula, not the
// quaternion/angle-axis path the component uses), poses at and near the Z-Y-Z singularity β = 0,
// and the declared ports and feedthrough.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "component_driver.hpp"
#include "mechsim/blocks/pose_error.hpp"
#include "mechsim/core/rotations.hpp"

namespace mechsim::test {
namespace {

using blocks::PoseError;
using core::Rz;

void initialize(Component& c) {
  ASSERT_EQ(c.enterInitialization(0.0, 0.0, 1.0), Status::ok) << c.lastMessage();
  ASSERT_EQ(c.exitInitialization(), Status::ok) << c.lastMessage();
}

// Rodrigues: rotation by |r| about r / |r|.
Eigen::Matrix3d rodrigues(const Eigen::Vector3d& r) {
  const double angle = r.norm();
  const Eigen::Matrix3d K = core::skew(r / angle);
  return Eigen::Matrix3d::Identity() + std::sin(angle) * K + (1.0 - std::cos(angle)) * K * K;
}

std::vector<double> pose(const Eigen::Vector3d& p, const Eigen::Vector3d& zyz) {
  return {p.x(), p.y(), p.z(), zyz.x(), zyz.y(), zyz.z()};
}

struct Errors {
  Eigen::Vector3d position, rotation;
  double norm, angle;
};

Errors evaluate(const std::vector<double>& desired, const std::vector<double>& measured) {
  PoseError e;
  initialize(e);
  setPort(e, "desired", desired);
  setPort(e, "measured", measured);
  const auto p = getPort(e, "position_error"), r = getPort(e, "orientation_error");
  return {{p[0], p[1], p[2]}, {r[0], r[1], r[2]}, get(e, "position_error.norm"), get(e, "orientation_error.angle")};
}

TEST(PoseError, PositionErrorIsDesiredMinusMeasured) {
  // Exact in binary: (1.5, -2, 0.25) - (0.5, 1, 0.25) = (1, -3, 0), norm sqrt(10).
  const Errors e = evaluate({1.5, -2.0, 0.25, 0.1, 0.2, 0.3}, {0.5, 1.0, 0.25, 0.1, 0.2, 0.3});
  EXPECT_EQ(e.position, Eigen::Vector3d(1.0, -3.0, 0.0));
  EXPECT_DOUBLE_EQ(e.norm, std::sqrt(10.0));
  EXPECT_LT(e.angle, 1e-15);  // identical angles: R_d R_m^T is I up to rounding (~1e-16)
}

TEST(PoseError, OrientationErrorIsTheRotationVectorOfRdRmT) {
  // R_d = rodrigues(r) R_m for known r from 4e-7 rad to 2.4 rad; desired angles from matrixToZyz.
  // The component must return r. Tolerance 1e-12 rad: the angle round trip and the matrix products
  // are accurate to a few 1e-16 each; 1e-12 leaves room for the conditioning of the Z-Y-Z round trip
  // at β = 0.7 and still fails on any sign, frame (R_m^T R_d) or axis error.
  const Eigen::Vector3d measured(0.3, 0.7, -0.2);
  const Eigen::Matrix3d Rm = core::zyzToMatrix(measured);
  for (const Eigen::Vector3d& r : {Eigen::Vector3d(1e-7, -2e-7, 3e-7), Eigen::Vector3d(0.01, 0.0, 0.0),
                                  Eigen::Vector3d(0.2, -0.4, 0.1), Eigen::Vector3d(-1.2, 1.9, 0.8)}) {
    const Eigen::Vector3d desired = core::matrixToZyz(rodrigues(r) * Rm);
    const Errors e = evaluate(pose({0, 0, 0}, desired), pose({0, 0, 0}, measured));
    EXPECT_LT((e.rotation - r).norm(), 1e-12) << "r = " << r.transpose();
    EXPECT_NEAR(e.angle, r.norm(), 1e-12);
    EXPECT_EQ(e.norm, 0.0);
  }
}

TEST(PoseError, StaysRightAtTheZyzSingularity) {
  // At β = 0 only α + γ is defined: R = Rz(α + γ). Tolerance 1e-14 rad: products of elementary
  // rotations and a quaternion logarithm of small angles, rounding only.
  // Same rotation, different angles (α, γ differ by 0.6 and -0.6): no error.
  Errors e = evaluate(pose({0, 0, 0}, {1.0, 0.0, -1.0}), pose({0, 0, 0}, {0.4, 0.0, -0.4}));
  EXPECT_LT(e.rotation.norm(), 1e-14);
  EXPECT_LT(e.angle, 1e-14);
  // Rz(0.5) Rz(-1 + 1.2)^T = Rz(0.3), whatever the split of α + γ.
  e = evaluate(pose({0, 0, 0}, {0.5, 0.0, 0.0}), pose({0, 0, 0}, {-1.0, 0.0, 1.2}));
  EXPECT_LT((e.rotation - Eigen::Vector3d(0, 0, 0.3)).norm(), 1e-14);
  // β = 1e-6 next to β = 0: Rz(a) Ry(b) Rz(-a) is the rotation by b about Rz(a) y = (-sin a, cos a, 0),
  // so the error of the desired identity is the rotation vector -b (-sin a, cos a, 0), although
  // the angle differences are (-3, -1e-6, 3).
  const double a = 1.0, b = 1e-6;
  e = evaluate(pose({0, 0, 0}, {-2.0, 0.0, 2.0}), pose({0, 0, 0}, {a, b, -a}));
  EXPECT_LT((e.rotation - (-b) * Eigen::Vector3d(-std::sin(a), std::cos(a), 0.0)).norm(), 1e-14);
  EXPECT_NEAR(e.angle, b, 1e-14);
}

TEST(PoseError, DeclaresPortsAndFeedthrough) {
  PoseError e;
  EXPECT_EQ(port(e, "desired").elements.size(), 6u);
  EXPECT_EQ(port(e, "measured").elements.size(), 6u);
  EXPECT_EQ(port(e, "position_error").elements.size(), 3u);
  EXPECT_EQ(port(e, "orientation_error").elements.size(), 3u);
  auto dependsOn = [&](const std::string& output) {
    for (const auto& v : e.info().variables)
      if (v.name == output) {
        std::vector<ValueRef> refs = v.dependsOn;
        std::sort(refs.begin(), refs.end());
        return refs;
      }
    ADD_FAILURE() << "no output " << output;
    return std::vector<ValueRef>{};
  };
  auto refs = [&](std::vector<std::string> names) {
    std::vector<ValueRef> r;
    for (const auto& n : names) r.push_back(valueRef(e, n));
    std::sort(r.begin(), r.end());
    return r;
  };
  EXPECT_EQ(dependsOn("position_error.y"), refs({"desired.y", "measured.y"}));
  EXPECT_EQ(dependsOn("position_error.norm"),
            refs({"desired.x", "desired.y", "desired.z", "measured.x", "measured.y", "measured.z"}));
  const auto angles = refs({"desired.alpha", "desired.beta", "desired.gamma", "measured.alpha", "measured.beta",
                            "measured.gamma"});
  for (const char* output : {"orientation_error.x", "orientation_error.y", "orientation_error.z", "orientation_error.angle"})
    EXPECT_EQ(dependsOn(output), angles) << output;
}

}  // namespace
}  // namespace mechsim::test
