// Every tree algorithm refuses wrong-size arguments with a message naming the function, the argument,
// the size given and the size expected (docs/ARCHITECTURE.md §5), one row per case.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "mechsim/core/aba.hpp"
#include "mechsim/core/crba.hpp"
#include "mechsim/core/error.hpp"
#include "mechsim/core/rnea.hpp"
#include "mechsim/core/tree_forward_dynamics.hpp"
#include "mechsim/core/tree_jacobian.hpp"
#include "mechsim/core/tree_kinematics.hpp"
#include "reference_chain.hpp"

namespace mechsim::core {
namespace {

TEST(TreeArgumentSizes, EveryEntryPointNamesTheWrongArgument) {
  const KinematicTree model = mechsim::test::referenceChain(5);
  const KinematicTree other = mechsim::test::referenceChain(4);
  TreeData data(model), foreign(other);
  ForwardDynamicsWorkspace work(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(5), v = q, a = q, shortV = Eigen::VectorXd::Zero(4);
  const std::vector<Vector6d> fewForces(2, Vector6d::Zero());
  Eigen::VectorXd out;
  Eigen::MatrixXd J;
  struct Case {
    const char* message;
    std::function<void()> call;
  };
  const std::vector<Case> cases = {
      {"rnea: q has size 4, expected 5", [&] { rnea(model, data, shortV, v, a); }},
      {"rnea: a has size 4, expected 5", [&] { rnea(model, data, q, v, shortV); }},
      {"rnea: fext (one per body) has size 2, expected 5", [&] { rnea(model, data, q, v, a, &fewForces); }},
      {"rnea: data (bodies) has size 4, expected 5", [&] { rnea(model, foreign, q, v, a); }},
      {"rnea: v has size 4, expected 5", [&] { nonLinearEffects(model, data, q, shortV); }},
      {"crba: q has size 4, expected 5", [&] { crba(model, data, shortV); }},
      {"aba: tau has size 4, expected 5", [&] { aba(model, data, q, v, shortV); }},
      {"forwardDynamics: v has size 4, expected 5", [&] { forwardDynamics(model, data, work, q, shortV, a, out); }},
      {"forwardKinematics: q has size 4, expected 5", [&] { forwardKinematics(model, data, shortV); }},
      {"forwardKinematics: v has size 4, expected 5", [&] { forwardKinematics(model, data, q, shortV); }},
      {"forwardKinematics: a has size 4, expected 5", [&] { forwardKinematics(model, data, q, v, shortV); }},
      {"pointJacobian: body index 5 out of range [0, 5)",
       [&] { pointJacobian(model, data, 5, Eigen::Vector3d::Zero(), J); }},
      {"pointJacobian: data (bodies) has size 4, expected 5",
       [&] { pointJacobian(model, foreign, 0, Eigen::Vector3d::Zero(), J); }},
  };
  for (const Case& c : cases) {
    try {
      c.call();
      ADD_FAILURE() << "no error, expected: " << c.message;
    } catch (const InvalidInputError& e) {
      EXPECT_EQ(std::string(e.what()), c.message);
    }
  }
}

}  // namespace
}  // namespace mechsim::core
