#include "mechsim/rus6/body_dynamics.hpp"

namespace mechsim::rus6 {

LegInertialForces legInertialForces(const Model& model, const LegKinematics& k) {
  LegInertialForces f;
  f.com = legCentresOfMass(model, k);
  f.crank = core::inertialWrench(model.crank(), k.Q5, f.com.aG2, k.omega2, k.alpha2, model.gravity());
  f.rod = core::inertialWrench(model.rod(), k.Q8, f.com.aG3, k.omega3, k.alpha3, model.gravity());
  const Eigen::Vector3d rodAboutB = f.rod.moment + (f.com.G3 - k.B).cross(f.rod.force);
  const Eigen::Vector3d legAboutA =
      f.crank.moment + (f.com.G2 - k.A).cross(f.crank.force) + f.rod.moment + (f.com.G3 - k.A).cross(f.rod.force);
  f.Qstar = {k.x4.dot(legAboutA), k.x4.dot(rodAboutB), k.z8.dot(rodAboutB)};
  return f;
}

core::Wrench platformRequiredWrench(const Model& model, const PlatformMotion& m, const ToolLoad& load) {
  const Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d lf = m.Q * model.parameters().lf;
  const Eigen::Vector3d ac = m.a + m.alpha.cross(lf) + m.omega.cross(m.omega.cross(lf));
  const core::Wrench p = core::inertialWrench(model.platform(), m.Q, m.a, m.omega, m.alpha, model.gravity());
  const core::Wrench c = core::inertialWrench(model.tool(), m.Q, ac, m.omega, m.alpha, model.gravity());
  const Eigen::Vector3d Ft = -load.force * e3, Mt = -load.moment * e3;
  core::Wrench w;
  w.force = p.force + c.force - Ft;
  w.moment = p.moment + c.moment + lf.cross(c.force) - (m.Q * model.parameters().lt).cross(Ft) - Mt;
  return w;
}

double toolPower(const Model& model, const PlatformMotion& m, const ToolLoad& load) {
  const Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d vt = m.v + m.omega.cross(m.Q * model.parameters().lt);
  return -load.force * e3.dot(vt) - load.moment * e3.dot(m.omega);
}

}  // namespace mechsim::rus6
