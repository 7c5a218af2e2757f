#pragma once
// HumanoidModel: the immutable 23-body, 28-DOF tree of humanoid.md §4–§5 built from HumanoidParameters.
// q (29) = [pelvis quaternion w,x,y,z; pelvis position; θ_1 … θ_22], ν (28) = [ω_c; v_c; θ̇_1 … θ̇_22],
// exactly the layout of core::KinematicTree with a free-flyer root, so core algorithms apply as is.
#include <array>
#include <string>
#include <vector>

#include "mechsim/core/kinematic_tree.hpp"
#include "mechsim/humanoid/parameters.hpp"

namespace mechsim::humanoid {

enum class Side { left = 0, right = 1 };
inline const char* sideName(Side s) { return s == Side::left ? "left" : "right"; }
inline double sideSign(Side s) { return s == Side::left ? 1.0 : -1.0; }

inline constexpr int kNq = 29, kNv = 28, kJoints = 22;

// Body indices of one leg, and the ν index of its first joint (hip_pitch); the leg's joints are
// hip_pitch, hip_roll, knee, ankle_pitch, ankle_roll, ankle_yaw, toe at v0 … v0 + 6.
struct LegBodies {
  int hipLink, thigh, shank, ankleGhost, ankle, foot, toes;
  int v0;
};

class HumanoidModel {
 public:
  explicit HumanoidModel(HumanoidParameters parameters = HumanoidParameters::defaults());

  const HumanoidParameters& parameters() const noexcept { return parameters_; }
  const core::KinematicTree& tree() const noexcept { return tree_; }
  const LegBodies& leg(Side s) const { return legs_[static_cast<std::size_t>(s)]; }
  // Joint names in ν order 6 … 27 (humanoid.md §5), e.g. "left.hip_pitch".
  const std::vector<std::string>& jointNames() const noexcept { return jointNames_; }

  double thighLength() const { return parameters_.z65; }  // L1
  double shankLength() const { return parameters_.z87; }  // L2
  // Hip centre offset from c in the pelvis frame: (0, s(y21 + y43), 0).
  Eigen::Vector3d hipOffset(Side s) const;
  // Sole point S from the ankle centre, in the foot frame Q_12: (0, 0, −(z1110 + z1312)).
  Eigen::Vector3d soleOffset() const;
  // Toe CoM (thesis foot point R_p) from the ankle centre, in Q_12, toe at its lock value.
  Eigen::Vector3d toeCgOffset(Side s) const;
  double toeLockValue(Side s) const;
  bool toeLocked(Side s) const;

 private:
  HumanoidParameters parameters_;
  core::KinematicTree tree_;
  std::array<LegBodies, 2> legs_{};
  std::vector<std::string> jointNames_;
};

// Named points of a leg (humanoid.md §4.1) from tree data after forwardKinematics.
struct LegPoints {
  Eigen::Vector3d hip, knee, ankle, sole, toeCg;
};
LegPoints legPoints(const HumanoidModel& model, const core::TreeData& data, Side s);

}  // namespace mechsim::humanoid
