// The singularity report of a failing simulation names the leg at the edge of the workspace: walked
// out from the home pose, the last reachable pose (found by bisection to 1e-9 m) has the
// leg the closed-form IK calls out of reach just beyond it, and that leg's Jacobian is near singular
// (the crank at its dead centre: D = 0 makes dS/dtheta rank 2; its smallest singular value grows
// like the square root of the distance to the edge, at 1e-9 m about 1e-5 m).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mechsim/rus6/singularity_report.hpp"
#include "rus6_test_helpers.hpp"

namespace {

using namespace mechsim::rus6;
using namespace mechsim::rus6::test;
using ::testing::HasSubstr;

// Along a direction 20° from +x, off the robot's mirror planes, so that one leg reaches its edge first.
PlatformMotion at(double s) {
  PlatformMotion m;
  m.r = {s * std::cos(0.35), s * std::sin(0.35), 0.3};
  return m;
}

TEST(Rus6SingularityReport, NamesTheLegAtTheEdgeOfTheWorkspace) {
  const Model model = makeModel();
  const Branch branch = assemblyBranch(AssemblyMode::A);
  IkSolution ik;
  double inside = 0.0, outside = 1.0;  // 1 m: beyond any reach
  ASSERT_THROW(inverseKinematics(model, at(outside), branch, IkLevel::position, ik), UnreachableLegsError);
  while (outside - inside > 1e-9) {
    const double mid = 0.5 * (inside + outside);
    try {
      inverseKinematics(model, at(mid), branch, IkLevel::position, ik);
      inside = mid;
    } catch (const UnreachableLegsError&) {
      outside = mid;
    }
  }
  std::vector<int> beyond;
  try {
    inverseKinematics(model, at(outside), branch, IkLevel::position, ik);
  } catch (const UnreachableLegsError& e) {
    beyond = e.legs();
  }
  ASSERT_EQ(beyond.size(), 1u);
  inverseKinematics(model, at(inside), branch, IkLevel::position, ik);
  const std::string report = singularityReport(ik);
  EXPECT_THAT(report, HasSubstr("leg " + std::to_string(beyond.front()) + " is nearest a singular pose"));
  EXPECT_LT(legSingularityMeasure(ik, beyond.front() - 1), 1e-3);

  // At home every leg is far from singular: the Jacobian of a leg with d6 = 0.15 m, d9 = 0.3 m has
  // singular values of some centimetres there.
  inverseKinematics(model, at(0.0), branch, IkLevel::position, ik);
  for (int i = 0; i < kLegs; ++i) EXPECT_GT(legSingularityMeasure(ik, i), 0.01) << "leg " << i + 1;
}

}  // namespace
