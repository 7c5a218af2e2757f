// Balanced gait: the lateral-sway pivot found by the search keeps the full-model ZMP inside the
// stance sole through single support, while the planar thesis gait puts it ~0.2 m medially.
#include <gtest/gtest.h>

#include <cstdio>

#include "mechsim/humanoid/balance.hpp"

namespace mechsim::test {
namespace {

using namespace humanoid;

TEST(HumanoidBalance, PlanarGaitZmpLeavesTheSoleBalancedGaitKeepsItInside) {
  const HumanoidModel model;
  GaitParameters gp;
  const ZmpExcursion planar = zmpExcursion(model, gp, 0.01);
  EXPECT_FALSE(planar.insideSole);
  EXPECT_GT(planar.maxLateral, 0.1);  // spec §10.4: about 0.2 m medial
  gp.swayPivot = balancedSwayPivot(model, gp, 0.01);
  const ZmpExcursion balanced = zmpExcursion(model, gp, 0.005);
  std::printf("planar: max lateral ZMP offset %.4f m; balanced: pivot %.5f m, lateral %.4f m, forward [%.4f, %.4f] m\n",
              planar.maxLateral, gp.swayPivot, balanced.maxLateral, balanced.minForward, balanced.maxForward);
  // The sole half width is 0.045 m: the search must bring the ZMP within it, everywhere.
  EXPECT_LT(balanced.maxLateral, model.parameters().soleHalfWidth);
  EXPECT_TRUE(balanced.insideSole) << "forward range [" << balanced.minForward << ", " << balanced.maxForward << "]";
}

}  // namespace
}  // namespace mechsim::test
