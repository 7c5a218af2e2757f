#include "mechsim/rus6/energy.hpp"

namespace mechsim::rus6 {

Energy legEnergy(const Model& model, const LegKinematics& k) {
  const LegCentresOfMass g = legCentresOfMass(model, k);
  const double gz = model.parameters().g;
  Energy e;
  e.kinetic = core::kineticEnergy(model.crank(), k.Q5, g.vG2, k.omega2) +
              core::kineticEnergy(model.rod(), k.Q8, g.vG3, k.omega3);
  e.potential = gz * (model.crank().mass * g.G2.z() + model.rod().mass * g.G3.z());
  return e;
}

Energy platformEnergy(const Model& model, const PlatformMotion& m) {
  const Eigen::Vector3d lf = m.Q * model.parameters().lf;
  const double gz = model.parameters().g;
  Energy e;
  e.kinetic = core::kineticEnergy(model.platform(), m.Q, m.v, m.omega) +
              core::kineticEnergy(model.tool(), m.Q, m.v + m.omega.cross(lf), m.omega);
  e.potential = gz * (model.platform().mass * m.r.z() + model.tool().mass * (m.r + lf).z());
  return e;
}

Energy mechanismEnergy(const Model& model, const IkSolution& ik) {
  Energy e = platformEnergy(model, ik.platform);
  for (const LegSolution& leg : ik.legs) e += legEnergy(model, leg.k);
  return e;
}

}  // namespace mechsim::rus6
