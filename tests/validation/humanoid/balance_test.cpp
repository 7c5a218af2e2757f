// Balanced gait: the lateral-sway pivot found by the search keeps the full-model ZMP inside the
// default stance sole through single support with the largest smallest margin, while the planar
// thesis gait puts it ~0.2 m medially.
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
  EXPECT_GT(planar.maxLateral, 0.1);  // humanoid.md §10.4: about 0.2 m medial
  gp.swayPivot = balancedSwayPivot(model, gp);
  const ZmpExcursion balanced = zmpExcursion(model, gp, 0.001);
  std::printf("planar: max lateral ZMP offset %.4f m; balanced: pivot %.5f m, lateral %.4f m, forward [%.4f, %.4f] m, "
              "smallest margin to the sole edge %.2e m\n",
              planar.maxLateral, gp.swayPivot, balanced.maxLateral, balanced.minForward, balanced.maxForward,
              balanced.minMargin);
  // Inside the default sole (0.045 m half width, 0.05 m heel), everywhere, sampled every 1 ms.
  EXPECT_LT(balanced.maxLateral, model.parameters().soleHalfWidth);
  EXPECT_GT(balanced.minForward, -model.parameters().soleHeel);
  EXPECT_GT(balanced.minMargin, 0.0);
  EXPECT_TRUE(balanced.insideSole) << "forward range [" << balanced.minForward << ", " << balanced.maxForward << "]";
  // The pivot maximises the smallest margin: 1 mm either side gives less (the margin changes by
  // ~1 mm per mm of pivot laterally, ~0.03 mm at the heel, far above the 10 µm search tolerance).
  for (double dA : {-1e-3, 1e-3}) {
    GaitParameters other = gp;
    other.swayPivot += dA;
    EXPECT_LT(zmpExcursion(model, other, 0.001).minMargin, balanced.minMargin) << "pivot " << other.swayPivot;
  }
}

}  // namespace
}  // namespace mechsim::test
