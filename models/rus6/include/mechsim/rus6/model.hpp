#pragma once
// The immutable rus6 model: validated parameters plus the per-leg constants derived from them once
// (base point A_i, motor frame Q4_i, R axis x_4, platform point s_i). Scratch data lives in the
// per-call structures of the algorithms (LegKinematics, IkSolution, ...), never here.
#include <Eigen/Core>
#include <array>

#include "mechsim/core/rigid_body.hpp"
#include "mechsim/rus6/parameters.hpp"

namespace mechsim::rus6 {

using Vector6d = Eigen::Matrix<double, 6, 1>;

struct LegConstants {
  Eigen::Vector3d A;    // R centre, world (rus6.md §3.3)
  Eigen::Matrix3d Q4;   // motor frame, Rz(δ2 + δ4)
  Eigen::Vector3d x4;   // R axis, world (= Q4 e1)
  Eigen::Vector3d s;    // S centre, platform frame (rus6.md §3.3)
  Eigen::Matrix3d Rz13; // Rz(δ13): frame 13 relative to the platform
  double d6, d9;
};

class Model {
 public:
  // Validates (throws InvalidInputError naming the parameter) and derives the leg constants.
  explicit Model(Parameters parameters);

  const Parameters& parameters() const noexcept { return p_; }
  const LegConstants& leg(int i) const noexcept { return legs_[i]; }  // i = 0..5 (leg i+1)
  // Bodies in their own frames: crank (frame 5), rod (frame 8), platform and body c (frame p).
  const core::RigidBodyInertia& crank() const noexcept { return crank_; }
  const core::RigidBodyInertia& rod() const noexcept { return rod_; }
  const core::RigidBodyInertia& platform() const noexcept { return platform_; }
  const core::RigidBodyInertia& tool() const noexcept { return tool_; }
  const Eigen::Vector3d& gravity() const noexcept { return gravity_; }  // (0, 0, −g)
  double totalMass() const noexcept;

 private:
  Parameters p_;
  std::array<LegConstants, kLegs> legs_;
  core::RigidBodyInertia crank_, rod_, platform_, tool_;
  Eigen::Vector3d gravity_;
};

}  // namespace mechsim::rus6
