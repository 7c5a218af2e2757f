// The angular outputs of trajectory.quintic on the thesis motion: ω against central differences of
// R(t) = Rz(α) Ry(β) Rz(γ) built from the block's own angle outputs (Ṙ Rᵀ = skew ω), ω̇ against the
// difference of its ω output, and both against the closed form of rus6.md §5.1.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>

#include "mechsim/core/rotations.hpp"
#include "thesis_trajectory.hpp"

namespace mechsim::test {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

struct Sample {
  Vector3d angles, rates, accelerations, omega, omegaDot;
};

Sample read(Component& c) {
  const auto position = getPort(c, "position"), velocity = getPort(c, "velocity"),
             acceleration = getPort(c, "acceleration"), omega = getPort(c, "angular_velocity"),
             omegaDot = getPort(c, "angular_acceleration");
  return {{position[3], position[4], position[5]},
          {velocity[3], velocity[4], velocity[5]},
          {acceleration[3], acceleration[4], acceleration[5]},
          {omega[0], omega[1], omega[2]},
          {omegaDot[0], omegaDot[1], omegaDot[2]}};
}

// The block's outputs at t − h, t, t + h (stepping one instance forward).
std::array<Sample, 3> samplesAround(double t, double h) {
  auto trajectory = makeThesisTrajectory();
  std::array<Sample, 3> samples;
  EXPECT_EQ(trajectory->doStep(0.0, t - h), Status::ok);
  samples[0] = read(*trajectory);
  EXPECT_EQ(trajectory->doStep(t - h, h), Status::ok);
  samples[1] = read(*trajectory);
  EXPECT_EQ(trajectory->doStep(t, h), Status::ok);
  samples[2] = read(*trajectory);
  return samples;
}

Matrix3d rotation(const Vector3d& zyz) {
  return (Eigen::AngleAxisd(zyz[0], Vector3d::UnitZ()) * Eigen::AngleAxisd(zyz[1], Vector3d::UnitY()) *
          Eigen::AngleAxisd(zyz[2], Vector3d::UnitZ()))
      .toRotationMatrix();
}

constexpr double kTimes[] = {0.5, 2.0, 3.7, 5.0, 6.3, 9.1};

TEST(TrajectoryRates, AngularVelocityAndAccelerationMatchCentralDifferences) {
  // h = 1e-5 s (rus6.md §10 test 3): truncation h²/6 |d³/dt³| ≲ 1e-12 for this slow motion, rounding
  // eps/h ≈ 1e-11; the 1e-9 bound of rus6.md §10 test 3 is well above both.
  const double h = 1e-5;
  for (double t : kTimes) {
    const auto s = samplesAround(t, h);
    const Matrix3d Rdot = (rotation(s[2].angles) - rotation(s[0].angles)) / (2 * h);
    const Matrix3d W = Rdot * rotation(s[1].angles).transpose();
    EXPECT_LT((s[1].omega - Vector3d(W(2, 1), W(0, 2), W(1, 0))).cwiseAbs().maxCoeff(), 1e-9) << t;
    EXPECT_LT((s[1].omegaDot - (s[2].omega - s[0].omega) / (2 * h)).cwiseAbs().maxCoeff(), 1e-9) << t;
  }
}

TEST(TrajectoryRates, MatchTheClosedFormOfTheRusSpec) {
  for (double t : kTimes) {
    const Sample s = samplesAround(t, 1e-3)[1];
    const double dpsi = s.rates[0], dtheta = s.rates[1], dphi = s.rates[2];
    // rus6.md §5.1: n_y = Rz(ψ) e2, n_z = Rz(ψ) Ry(θ) e3.
    const Vector3d e3 = Vector3d::UnitZ();
    const Vector3d ny = core::Rz(s.angles[0]) * Vector3d::UnitY();
    const Vector3d nz = core::Rz(s.angles[0]) * core::Ry(s.angles[1]) * e3;
    const Vector3d omega = dpsi * e3 + dtheta * ny + dphi * nz;
    const Vector3d alpha = s.accelerations[0] * e3 + s.accelerations[1] * ny + s.accelerations[2] * nz +
                           dpsi * dtheta * e3.cross(ny) + dphi * (dpsi * e3 + dtheta * ny).cross(nz);
    // Sums of a few O(0.1) products: a few ulp.
    EXPECT_LT((s.omega - omega).cwiseAbs().maxCoeff(), 1e-15) << t;
    EXPECT_LT((s.omegaDot - alpha).cwiseAbs().maxCoeff(), 1e-15) << t;
  }
}

}  // namespace
}  // namespace mechsim::test
