#pragma once
// Helpers for the humanoid validation tests: random configurations inside the IK branches, and IK
// targets read back from forward kinematics.
#include <random>

#include <Eigen/Geometry>

#include "mechsim/core/tree_kinematics.hpp"
#include "mechsim/humanoid/leg_ik.hpp"

namespace mechsim::test {

inline Eigen::VectorXd randomHumanoidState(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(humanoid::kNq);
  const Eigen::Quaterniond r = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
  q.head<4>() << std::abs(r.w()), r.w() < 0 ? -r.x() : r.x(), r.w() < 0 ? -r.y() : r.y(), r.w() < 0 ? -r.z() : r.z();
  q.segment<3>(4) << u(rng), u(rng), u(rng);
  for (int leg = 0; leg < 2; ++leg) {
    const int i = 7 + 7 * leg;
    // Inside the branches of humanoid.md §8.2 and away from the singular sets: θ_76 ∈ [0.2, 2.4],
    // |θ_54| ≤ 1.1, |θ_109| ≤ 1.1; pitch and yaw anywhere in (−π, π).
    q.segment<7>(i) << 3.0 * u(rng), 1.1 * u(rng), 1.3 + 1.1 * u(rng), 3.0 * u(rng), 1.1 * u(rng), 3.0 * u(rng), 0.0;
  }
  for (int j = 0; j < 8; ++j) q[21 + j] = u(rng);
  return q;
}

// IK target (ankle centres, toes frames) and pelvis motion from a state.
inline humanoid::IkTarget targetFromState(const humanoid::HumanoidModel& model, core::TreeData& d,
                                          const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                          const Eigen::VectorXd& a) {
  core::forwardKinematics(model.tree(), d, q, v, a);
  humanoid::IkTarget t;
  auto frame = [&](int body, const Eigen::Vector3d& point, humanoid::FrameMotion& f) {
    const auto k = static_cast<std::size_t>(body);
    f.Q = d.R[k];
    f.position = point;
    const core::Vector6d vel = core::pointVelocity(d, body, point), acc = core::pointAcceleration(d, body, point);
    f.omega = vel.head<3>();
    f.velocity = vel.tail<3>();
    f.alpha = acc.head<3>();
    f.acceleration = acc.tail<3>();
  };
  frame(0, d.p[0], t.pelvis);
  for (humanoid::Side s : {humanoid::Side::left, humanoid::Side::right}) {
    const auto& leg = model.leg(s);
    const Eigen::Vector3d point = model.parameters().ikFootPoint == humanoid::FootPoint::ankle
                                      ? Eigen::Vector3d(d.p[static_cast<std::size_t>(leg.ankleGhost)])
                                      : Eigen::Vector3d(d.com[static_cast<std::size_t>(leg.toes)]);
    frame(leg.toes, point, t.foot[static_cast<int>(s)]);
  }
  t.upperQ = q.tail<8>();
  t.upperV = v.tail<8>();
  t.upperA = a.tail<8>();
  return t;
}

}  // namespace mechsim::test
