#pragma once
// The loads every dynamics formulation of the mechanism needs (rrrur3.md §6.1, §7.1), computed once per
// state: frames of each chain, and for each body its d'Alembert wrench D = [m (a_G − g); I α + ω × I ω]
// about its CoG in world coordinates (statics: a_G = ω = α = 0, so D = −weight exactly), and the
// external platform load F_e in world coordinates at P.
#include <array>

#include "mechsim/core/rigid_body.hpp"
#include "mechsim/rrrur3/chain_kinematics.hpp"
#include "mechsim/rrrur3/inverse_kinematics.hpp"

namespace mechsim::rrrur3 {

struct BodyLoad {
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();  // world
  core::Wrench dAlembert;                         // about the CoG, world
};

struct MechanismLoads {
  std::array<ChainFrames, kChains> frames;
  std::array<std::array<BodyLoad, kLinks>, kChains> links;
  BodyLoad platform;            // whole body 5, moved with chain 1's tip (any chain on an IK solution)
  core::Wrench externalAtP;     // F_e in world coordinates, moment about P
};

// F_e = [f; m] in frame 17 (default) or frame 0 (fe_world_fixed), as world force and moment at P.
core::Wrench externalLoadWorld(const Model& model, const Eigen::Matrix3d& platformRotation, const Vector6d& fe);

// D of link b (0..3) of a chain, and of a share of the platform moved with the chain's tip.
BodyLoad linkLoad(const Model& model, int chain, int b, const ChainFrames& f, const ChainMotion& m);
BodyLoad platformLoad(const Model& model, const ChainFrames& f, const ChainMotion& m, double share);

MechanismLoads computeLoads(const Model& model, const JointVector& q, const JointVector& qd, const JointVector& qdd,
                            const Vector6d& fe);
// The same at the frames of q (chainFrames of each chain), for several load cases at one configuration.
MechanismLoads computeLoads(const Model& model, const std::array<ChainFrames, kChains>& frames, const JointVector& qd,
                            const JointVector& qdd, const Vector6d& fe);

// τ_j = z_j · (resultant moment about o_j of the link D's distal to joint j and of a tip wrench
// (force, moment about P) carried by the platform-side body): the torques that hold the open chain.
// Linear in the tip wrench: τ = τ_links + J_iᵀ tip.
Vector6d jointTorques(const ChainFrames& f, const std::array<BodyLoad, kLinks>& links, const core::Wrench& tipAtP);

}  // namespace mechsim::rrrur3
