#pragma once
// Each chain as an open serial chain carrying a share of the platform (rrrur3.md §8.1), as a core
// KinematicTree: the three frame-17 copies coincide on the constraint manifold, so the shares add
// up to the real platform and M(q) = blkdiag(M_1, M_2, M_3).
//
// ID_i(q, q̇, q̈) = M_i q̈ + c_i − Q_i comes from core::rnea with gravity and the chain's share of
// F_e; M_i from core::crba.
#include <optional>
#include <vector>

#include "mechsim/core/kinematic_tree.hpp"
#include "mechsim/rrrur3/chain_kinematics.hpp"

namespace mechsim::rrrur3 {

// Fraction of the platform (mass, inertia, weight and F_e) that each chain carries.
using PlatformShares = std::array<double, kChains>;
inline constexpr PlatformShares kEqualShares = {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};

// Holds the trees (model) and their scratch (data): use one instance per thread.
class OpenChainDynamics {
 public:
  explicit OpenChainDynamics(const Model& model, const PlatformShares& shares = kEqualShares);

  // M_i q̈ + c_i − Q_i; `frames` is chainFrames(q) (it places F_e at P and, by default, in frame 17).
  Vector6d inverseDynamics(int chain, const ChainFrames& frames, const Vector6d& q, const Vector6d& qd,
                           const Vector6d& qdd, const Vector6d& fe) const;
  Matrix6d massMatrix(int chain, const Vector6d& q) const;
  // Kinetic + potential (−Σ m g0·r_G) energy of the chain's links and platform share.
  double energy(int chain, const Vector6d& q, const Vector6d& qd) const;
  const PlatformShares& shares() const noexcept { return shares_; }

 private:
  const Model& model_;
  PlatformShares shares_;
  std::array<core::KinematicTree, kChains> trees_;
  mutable std::vector<core::TreeData> data_;
  mutable Eigen::VectorXd q_, v_, a_;     // rnea takes dynamic vectors: reuse these, no allocation
  mutable std::vector<core::Vector6d> fext_;
};

}  // namespace mechsim::rrrur3
