#include "mechsim/core/tree_forward_dynamics.hpp"

#include "mechsim/core/argument_checks.hpp"
#include "mechsim/core/crba.hpp"
#include "mechsim/core/rnea.hpp"

namespace mechsim::core {

ForwardDynamicsWorkspace::ForwardDynamicsWorkspace(const KinematicTree& model)
    : llt(model.nv()), rhs(model.nv()) {}

void forwardDynamics(const KinematicTree& model, TreeData& data, ForwardDynamicsWorkspace& work,
                     const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& tau,
                     Eigen::VectorXd& a, const std::vector<Vector6d>* fext) {
  checkTreeArguments("forwardDynamics", model, data, q, {{"v", &v}, {"tau", &tau}}, fext);
  work.rhs = tau - nonLinearEffects(model, data, q, v, fext);
  work.llt.compute(crba(model, data, q));
  a = work.llt.solve(work.rhs);
}

}  // namespace mechsim::core
