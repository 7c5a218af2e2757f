#pragma once
// The 10-15-6 quintic point-to-point profile: s(τ) = 10τ³ − 15τ⁴ + 6τ⁵, τ = (t − t0)/T clamped to
// [0, 1], so position, velocity and acceleration are zero-rate at both ends.

namespace mechsim::core {

struct ProfilePoint {
  double position, velocity, acceleration;
};

// Moves from `start` to `end`, beginning at startTime and lasting duration (> 0).
ProfilePoint quinticProfile(double start, double end, double startTime, double duration, double t);

}  // namespace mechsim::core
