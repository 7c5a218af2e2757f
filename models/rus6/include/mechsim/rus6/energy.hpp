#pragma once
// Kinetic and potential energy of the rus6 bodies (V = Σ m g z_CoM), for the power balance of the
// inverse dynamics and the monitoring of the forward dynamics.
#include "mechsim/rus6/inverse_kinematics.hpp"

namespace mechsim::rus6 {

struct Energy {
  double kinetic = 0, potential = 0;
  double total() const noexcept { return kinetic + potential; }
  Energy& operator+=(const Energy& e) noexcept {
    kinetic += e.kinetic;
    potential += e.potential;
    return *this;
  }
};

// Crank + rod of one leg (needs the velocity level).
Energy legEnergy(const Model& model, const LegKinematics& k);
// Platform + body c.
Energy platformEnergy(const Model& model, const PlatformMotion& m);
// The whole robot (`ik` solved to the velocity level).
Energy mechanismEnergy(const Model& model, const IkSolution& ik);

}  // namespace mechsim::rus6
