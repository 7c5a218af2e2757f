#include "mechsim/rus6/leg_kinematics.hpp"

#include "mechsim/core/rotations.hpp"

namespace mechsim::rus6 {

void setLegPosition(const Model& model, int i, const Eigen::Vector3d& theta, LegKinematics& k) {
  const LegConstants& leg = model.leg(i);
  k.theta = theta;
  k.Q5 = leg.Q4 * core::Rx(theta[0]);
  // x_7 = x_5 = x_4, so Q8 = Q4 Rx(θ5 + θ7) Rz(θ8) (rus6.md §3.2).
  k.Q8 = leg.Q4 * core::Rx(theta[0] + theta[1]) * core::Rz(theta[2]);
  k.A = leg.A;
  k.a = leg.d6 * k.Q5.col(1);
  k.b = leg.d9 * k.Q8.col(1);
  k.B = k.A + k.a;
  k.S = k.B + k.b;
  k.x4 = leg.x4;
  k.x8 = k.Q8.col(0);
  k.z8 = k.Q8.col(2);
  k.J.col(0) = k.x4.cross(k.S - k.A);
  k.J.col(1) = k.x4.cross(k.b);
  k.J.col(2) = k.z8.cross(k.b);
  k.D = k.b.dot(k.x4.cross(k.a));
}

void setLegVelocity(const Eigen::Vector3d& thetaDot, LegKinematics& k) {
  k.thetaDot = thetaDot;
  const double crankRate = thetaDot[0], crossRate = thetaDot[0] + thetaDot[1];
  k.omega2 = crankRate * k.x4;
  // z_8 is fixed in frame 7, which turns at (θ̇5 + θ̇7) x_4.
  k.omega3 = crossRate * k.x4 + thetaDot[2] * k.z8;
  k.Bdot = k.omega2.cross(k.a);
  k.Sdot = k.Bdot + k.omega3.cross(k.b);
  k.c = k.omega2.cross(k.omega2.cross(k.a)) + k.omega3.cross(k.omega3.cross(k.b)) +
        crossRate * thetaDot[2] * k.x4.cross(k.z8).cross(k.b);
}

void setLegAcceleration(const Eigen::Vector3d& thetaDdot, LegKinematics& k) {
  k.thetaDdot = thetaDdot;
  k.alpha2 = thetaDdot[0] * k.x4;
  k.alpha3 = (thetaDdot[0] + thetaDdot[1]) * k.x4 + thetaDdot[2] * k.z8 +
             (k.thetaDot[0] + k.thetaDot[1]) * k.thetaDot[2] * k.x4.cross(k.z8);
  k.Bddot = k.alpha2.cross(k.a) + k.omega2.cross(k.omega2.cross(k.a));
  k.Sddot = k.Bddot + k.alpha3.cross(k.b) + k.omega3.cross(k.omega3.cross(k.b));
}

LegCentresOfMass legCentresOfMass(const Model& model, const LegKinematics& k) {
  const Parameters& p = model.parameters();
  const Eigen::Vector3d r2 = p.dG2 * k.Q5.col(1), r3 = p.dG3 * k.Q8.col(1);  // A → G2, B → G3
  LegCentresOfMass g;
  g.G2 = k.A + r2;
  g.G3 = k.B + r3;
  g.vG2 = k.omega2.cross(r2);
  g.vG3 = k.Bdot + k.omega3.cross(r3);
  g.aG2 = k.alpha2.cross(r2) + k.omega2.cross(k.omega2.cross(r2));
  g.aG3 = k.Bddot + k.alpha3.cross(r3) + k.omega3.cross(k.omega3.cross(r3));
  return g;
}

}  // namespace mechsim::rus6
