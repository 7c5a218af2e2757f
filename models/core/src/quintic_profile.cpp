#include "mechsim/core/quintic_profile.hpp"

#include <cmath>

#include "mechsim/core/error.hpp"

namespace mechsim::core {

ProfilePoint quinticProfile(double start, double end, double startTime, double duration, double t) {
  if (!(duration > 0.0) || !std::isfinite(duration))
    throw InvalidInputError("quinticProfile: duration must be finite and > 0");
  const double delta = end - start;
  if (t <= startTime) return {start, 0.0, 0.0};
  if (t >= startTime + duration) return {end, 0.0, 0.0};
  const double tau = (t - startTime) / duration;
  const double tau2 = tau * tau, tau3 = tau2 * tau;
  const double s = tau3 * (10.0 - 15.0 * tau + 6.0 * tau2);
  const double ds = 30.0 * tau2 * (1.0 - 2.0 * tau + tau2);
  const double dds = 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * tau2);
  return {start + delta * s, delta * ds / duration, delta * dds / (duration * duration)};
}

}  // namespace mechsim::core
