#include "mechsim/rus6/inverse_dynamics.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <sstream>

namespace mechsim::rus6 {

double parallelSingularityMeasure(const IkSolution& ik) {
  Eigen::Matrix<double, 6, 6> Jx;
  for (int i = 0; i < kLegs; ++i) {
    const LegKinematics& k = ik.legs[i].k;
    const Eigen::Vector3d bHat = k.b.normalized(), rho = k.S - ik.platform.r;
    Jx.row(i) << bHat.transpose(), rho.cross(bHat).transpose();
  }
  return Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>>(Jx).singularValues()[5];
}

void requireDynamicallyRegular(const Model& model, const IkSolution& ik) {
  std::vector<int> dead;
  std::string message;
  for (int i = 0; i < kLegs; ++i)
    if (ik.legs[i].deadCentre) {
      dead.push_back(i + 1);
      message += (message.empty() ? "" : "; ") + std::string("leg ") + std::to_string(i + 1) +
                 ": crank dead-centre, theta5 rate undefined";
    }
  if (!dead.empty()) throw SingularLegsError("rus6 inverse dynamics: " + message, dead);
  const double sigmaMin = parallelSingularityMeasure(ik);
  if (sigmaMin < model.parameters().eps.epsII) {
    std::ostringstream os;
    os << "rus6 inverse dynamics: parallel singularity: rod lines dependent (sigma_min(J_x) = " << sigmaMin
       << " < eps_II = " << model.parameters().eps.epsII << ")";
    throw core::SingularityError(os.str());
  }
}

void inverseDynamics(const Model& model, const IkSolution& ik, const ToolLoad& load, DynamicsResult& result) {
  requireDynamicallyRegular(model, ik);
  std::array<LegInertialForces, kLegs> inertial;
  std::array<Eigen::Vector3d, kLegs> k, h;
  Eigen::Matrix<double, 6, 6> Jt;  // = J_θxᵀ: columns [k_i; ρ_i × k_i]
  const core::Wrench required = platformRequiredWrench(model, ik.platform, load);
  Vector6d rhs;
  rhs << required.force, required.moment;
  for (int i = 0; i < kLegs; ++i) {
    const LegKinematics& leg = ik.legs[i].k;
    inertial[i] = legInertialForces(model, leg);
    // Jᵀ F9 = (t, 0, 0) − Q*: F9 = t k + h with k = J⁻ᵀ e1 = b / D.
    k[i] = leg.b / leg.D;
    h[i] = -leg.J.transpose().partialPivLu().solve(inertial[i].Qstar);
    const Eigen::Vector3d rho = leg.S - ik.platform.r;
    Jt.col(i) << k[i], rho.cross(k[i]);
    rhs.head<3>() -= h[i];
    rhs.tail<3>() -= rho.cross(h[i]);
  }
  result.tau = Jt.partialPivLu().solve(rhs);
  for (int i = 0; i < kLegs; ++i) {
    const LegKinematics& leg = ik.legs[i].k;
    const LegInertialForces& f = inertial[i];
    LegReactions& r = result.legs[i];
    r.F9 = result.tau[i] * k[i] + h[i];
    r.F8 = r.F9 + f.rod.force;
    r.M8 = f.rod.moment - (leg.B - f.com.G3).cross(r.F8) + (leg.S - f.com.G3).cross(r.F9);
    r.F5 = r.F8 + f.crank.force;
    // M5 + t x4 = M*2 − (A − G2) × F5 + (B − G2) × F8 + M8.
    const Eigen::Vector3d total = f.crank.moment - (leg.A - f.com.G2).cross(r.F5) + (leg.B - f.com.G2).cross(r.F8) + r.M8;
    r.M5 = total - result.tau[i] * leg.x4;
  }
}

}  // namespace mechsim::rus6
