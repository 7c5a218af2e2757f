#pragma once
// Each chain as an open serial chain carrying a share of the platform (spec §8.1): the three
// frame-17 copies coincide on the constraint manifold, so the shares add up to the real platform
// and M(q) = blkdiag(M_1, M_2, M_3).
//
// ID_i(q, q̇, q̈) = M_i q̈ + c_i − Q_i is a recursive Newton–Euler pass (§7.1 forward, jointTorques
// backward) with gravity and the chain's share of F_e as the applied loads.
#include "mechsim/rrrur3/body_loads.hpp"

namespace mechsim::rrrur3 {

// Fraction of the platform (mass, inertia, weight and F_e) that each chain carries.
using PlatformShares = std::array<double, kChains>;
inline constexpr PlatformShares kEqualShares = {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};

Vector6d chainInverseDynamics(const Model& model, int chain, const ChainFrames& frames, const Vector6d& qd,
                              const Vector6d& qdd, const Vector6d& fe, double share);
// M_i column k = ID_i(q, 0, e_k) − ID_i(q, 0, 0).
Matrix6d chainMassMatrix(const Model& model, int chain, const ChainFrames& frames, double share);
// Kinetic and potential (−Σ m g0·r_G) energy of the chain's links and platform share.
double chainEnergy(const Model& model, int chain, const ChainFrames& frames, const Vector6d& qd, double share);

}  // namespace mechsim::rrrur3
