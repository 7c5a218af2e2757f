// The 10-15-6 quintic profile: boundary values, clamping, the exact midpoint and peak values, and
// its derivatives against central differences of itself.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mechsim/core/error.hpp"
#include "mechsim/core/quintic_profile.hpp"
#include "mechsim/test/finite_difference.hpp"

namespace mechsim::core {
namespace {

constexpr double kStart = -0.4, kEnd = 1.3, kT0 = 2.0, kDuration = 3.0;

ProfilePoint at(double t) { return quinticProfile(kStart, kEnd, kT0, kDuration, t); }

TEST(QuinticProfile, BoundaryValuesAndClamping) {
  // s(0) = 0 and s(1) = 1 exactly, derivatives vanish exactly at both ends.
  for (double t : {kT0 - 1.0, kT0}) {
    EXPECT_EQ(at(t).position, kStart) << t;
    EXPECT_EQ(at(t).velocity, 0.0) << t;
    EXPECT_EQ(at(t).acceleration, 0.0) << t;
  }
  for (double t : {kT0 + kDuration, kT0 + kDuration + 5.0}) {
    EXPECT_EQ(at(t).position, kEnd) << t;
    EXPECT_EQ(at(t).velocity, 0.0) << t;
    EXPECT_EQ(at(t).acceleration, 0.0) << t;
  }
  // Continuity into the ends: at τ = 1e-4 the position is off by 10 τ³ Δ = 1.7e-11, the velocity by
  // 30 τ² Δ/T = 1.7e-7, the acceleration by 60 τ Δ/T² = 1.1e-3 (the bounds below are about 2×).
  const double inside = kT0 + 1e-4 * kDuration;
  EXPECT_NEAR(at(inside).position, kStart, 4e-11);
  EXPECT_NEAR(at(inside).velocity, 0.0, 4e-7);
  EXPECT_NEAR(at(inside).acceleration, 0.0, 2.4e-3);
}

TEST(QuinticProfile, MidpointAndPeakValues) {
  const double delta = kEnd - kStart, mid = kT0 + kDuration / 2;
  // s(½) = ½, s'(½) = 15/8, s''(½) = 0: exact formulas, a few ulp of rounding.
  EXPECT_NEAR(at(mid).position, kStart + delta / 2, 1e-15);
  EXPECT_NEAR(at(mid).velocity, 15.0 / 8.0 * delta / kDuration, 1e-15);
  EXPECT_NEAR(at(mid).acceleration, 0.0, 1e-15);
  // s'' peaks at τ = ½ ∓ √3/6 with value ±10√3/3.
  const double tauPeak = 0.5 - std::sqrt(3.0) / 6.0;
  EXPECT_NEAR(at(kT0 + tauPeak * kDuration).acceleration, 10.0 * std::sqrt(3.0) / 3.0 * delta / (kDuration * kDuration),
              1e-14);
}

TEST(QuinticProfile, DerivativesMatchCentralDifferences) {
  const auto position = [](double t) { return Eigen::VectorXd::Constant(1, at(t).position); };
  const auto velocity = [](double t) { return Eigen::VectorXd::Constant(1, at(t).velocity); };
  for (double t : {kT0 + 0.1, kT0 + 0.9, kT0 + 1.5, kT0 + 2.2, kT0 + 2.95}) {
    // h = 1e-5 s: truncation h²/6 |s'''| Δ/T³ ≈ 1e-10 · 4, rounding 1e-16/1e-5: tolerance 1e-8.
    EXPECT_NEAR(at(t).velocity, test::centralDifference(position, t, 1e-5)[0], 1e-8) << t;
    EXPECT_NEAR(at(t).acceleration, test::centralDifference(velocity, t, 1e-5)[0], 1e-8) << t;
  }
}

TEST(QuinticProfile, RefusesNonPositiveDuration) {
  for (double duration : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::nan("")})
    EXPECT_THROW(quinticProfile(0.0, 1.0, 0.0, duration, 0.5), InvalidInputError) << duration;
}

}  // namespace
}  // namespace mechsim::core
