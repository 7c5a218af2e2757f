#include "mechsim/humanoid/stance_weld.hpp"

#include <Eigen/LU>

#include "mechsim/core/tree_jacobian.hpp"
#include "mechsim/core/tree_kinematics.hpp"

namespace mechsim::humanoid {

StanceWeld::StanceWeld(const HumanoidModel& model) : model_(model), data_(model.tree()), J_(6, kNv) {}

WeldTarget StanceWeld::pose(const core::TreeData& d, Side s) const {
  const LegBodies& leg = model_.leg(s);
  return {d.R[static_cast<std::size_t>(leg.toes)], legPoints(model_, d, s).sole};
}

void StanceWeld::jacobian(const core::TreeData& d, Side s, Eigen::MatrixXd& J) const {
  core::pointJacobian(model_.tree(), d, model_.leg(s).toes, legPoints(model_, d, s).sole, J);
}

core::Vector6d StanceWeld::velocityProduct(const core::TreeData& d, Side s) const {
  return core::pointAcceleration(d, model_.leg(s).toes, legPoints(model_, d, s).sole);
}

core::Vector6d StanceWeld::residual(const core::TreeData& d, Side s, const WeldTarget& target) const {
  const WeldTarget now = pose(d, s);
  const Eigen::Matrix3d E = now.Q * target.Q.transpose();
  core::Vector6d phi;
  phi << 0.5 * (E(2, 1) - E(1, 2)), 0.5 * (E(0, 2) - E(2, 0)), 0.5 * (E(1, 0) - E(0, 1)), now.S - target.S;
  return phi;
}

void StanceWeld::residualJacobian(const core::TreeData& d, Side s, const WeldTarget& target, const Eigen::MatrixXd& J,
                                  Eigen::MatrixXd& JPhi) const {
  const Eigen::Matrix3d E = pose(d, s).Q * target.Q.transpose();
  const Eigen::Matrix3d factor = 0.5 * (E.trace() * Eigen::Matrix3d::Identity() - E);
  JPhi.resize(6, J.cols());
  JPhi.topRows<3>().noalias() = factor * J.topRows<3>();
  JPhi.bottomRows<3>() = J.bottomRows<3>();
}

void StanceWeld::setBaseAcceleration(const Eigen::VectorXd& q, const Eigen::VectorXd& v, Side s, Eigen::VectorXd& a) {
  a.head<6>().setZero();
  core::forwardKinematics(model_.tree(), data_, q, v, a);
  const core::Vector6d rest = velocityProduct(data_, s);  // J_joints a_joints + J̇_S ν
  jacobian(data_, s, J_);
  a.head<6>() = -J_.leftCols<6>().partialPivLu().solve(rest);
}

}  // namespace mechsim::humanoid
