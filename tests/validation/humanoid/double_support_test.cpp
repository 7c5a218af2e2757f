// V23: physical-mode inverse dynamics in double support returns the minimum-norm split of the
// ground wrench between the two feet (moments weighted by 1/ℓ², ℓ = physical.ds_length), with the
// warning of humanoid.md §10.4. The references are independent of the solver: the total ground wrench from
// the CoM accelerations (Newton–Euler of the whole body) and the optimality condition of a weighted
// least-norm problem (λ ⟂_W every equal-and-opposite wrench pair).
#include <gtest/gtest.h>

#include "mechsim/core/tree_kinematics.hpp"
#include "mechsim/humanoid/gait.hpp"
#include "mechsim/humanoid/inverse_dynamics.hpp"

namespace mechsim::test {
namespace {

using namespace humanoid;

TEST(HumanoidPhysicalMode, DoubleSupportIsTheMinimumNormSplitWithAWarning) {
  const HumanoidModel model;
  LegIk ik(model);
  HumanoidInverseDynamics id(model);
  const Gait gait{GaitParameters{}};
  core::TreeData d(model.tree());
  const double l = model.parameters().dsLength;
  for (double t : {0.0, 0.13, 0.37}) {  // a user trajectory: the R1 poses with both feet declared stance
    const GaitSample g = gait.sample(t);
    const IkTarget target = g.ikTarget();
    Eigen::VectorXd q, v, a;
    ik.solve(target, IkLevel::acceleration, q, v, a);
    const bool both[2] = {true, true};
    InverseDynamicsResult r;
    id.compute(q, v, a, both, r);
    EXPECT_EQ(r.warning, "humanoid inverse dynamics: double support is statically indeterminate; minimum-norm split");
    ASSERT_TRUE(r.foot[0].active && r.foot[1].active);
    // The 6 base equations hold: residual of O(600) N sums at round-off (1e-10, as V22).
    EXPECT_LT(r.baseResidual.cwiseAbs().maxCoeff(), 1e-10) << t;

    core::forwardKinematics(model.tree(), d, q, v, a);
    Eigen::Vector3d S[2];
    for (Side s : {Side::left, Side::right}) {
      const auto& leg = model.leg(s);
      S[static_cast<int>(s)] = d.p[static_cast<std::size_t>(leg.ankleGhost)] +
                               d.R[static_cast<std::size_t>(leg.foot)] * model.soleOffset();
    }
    // Total force = Σ m_k a_Gk − M g_vec (whole-body Newton), 1e-9 relative (round-off of O(600) N).
    Eigen::Vector3d f = -model.tree().totalMass() * model.tree().gravity();
    for (int k = 0; k < kBodyCount; ++k)
      f += model.tree().body(k).inertia.mass * core::pointAcceleration(d, k, d.com[static_cast<std::size_t>(k)]).tail<3>();
    EXPECT_LT((r.foot[0].force + r.foot[1].force - f).norm(), 1e-9 * f.norm()) << t;

    // Optimality: for each of the 6 unit wrench pairs δ = (w at S_L on the left foot, −w on the
    // right foot, moved to S_R), which leave the base equations unchanged, Σ n·δn/ℓ² + f·δf = 0.
    // Scale: |λ| ~ 600 N, so 1e-9 relative of the products is round-off.
    for (int j = 0; j < 6; ++j) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero(), fl = Eigen::Vector3d::Zero();
      (j < 3 ? n : fl)[j % 3] = 1.0;
      const Eigen::Vector3d nR = -(n + (S[0] - S[1]).cross(fl)), fR = -fl;
      const double inner = (r.foot[0].moment.dot(n) + r.foot[1].moment.dot(nR)) / (l * l) +
                           r.foot[0].force.dot(fl) + r.foot[1].force.dot(fR);
      EXPECT_NEAR(inner, 0.0, 1e-9 * f.norm() / (l * l)) << "t " << t << " pair " << j;
    }
    // Symmetric load sharing is not the answer in general, but both feet carry weight here.
    EXPECT_GT(r.foot[0].force.z(), 0.0);
    EXPECT_GT(r.foot[1].force.z(), 0.0);
  }
}

}  // namespace
}  // namespace mechsim::test
