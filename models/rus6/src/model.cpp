#include "mechsim/rus6/model.hpp"

#include <cmath>

#include "mechsim/core/rotations.hpp"

namespace mechsim::rus6 {

Model::Model(Parameters parameters) : p_(std::move(parameters)) {
  validate(p_);
  for (int i = 0; i < kLegs; ++i) {
    const LegGeometry& g = p_.legs[i];
    LegConstants& c = legs_[i];
    c.A = g.d3 * Eigen::Vector3d(std::cos(g.delta2), std::sin(g.delta2), 0.0);
    c.Q4 = core::Rz(g.delta2 + g.delta4);
    c.x4 = c.Q4.col(0);
    c.s = g.d14 * Eigen::Vector3d(std::cos(g.delta13), std::sin(g.delta13), 0.0);
    c.Rz13 = core::Rz(g.delta13);
    c.d6 = g.d6;
    c.d9 = g.d9;
  }
  // The crank and rod lie along their local y, their CoMs at d_G2 and d_G3 from A and B (rus6.md §2).
  crank_ = {p_.m2, Eigen::Vector3d(0, p_.dG2, 0), p_.I25};
  rod_ = {p_.m3, Eigen::Vector3d(0, p_.dG3, 0), p_.I38};
  platform_ = {p_.mp, Eigen::Vector3d::Zero(), p_.Ipp};  // R_p is the platform CoM (R3)
  tool_ = {p_.mc, p_.lf, p_.Icp};
  gravity_ = {0, 0, -p_.g};
}

double Model::totalMass() const noexcept { return kLegs * (p_.m2 + p_.m3) + p_.mp + p_.mc; }

}  // namespace mechsim::rus6
