#pragma once
// The slider-crank's component kinds, for the plugin descriptor. Each factory returns a new instance
// or nullptr, never throws.
#include "mechsim/component.hpp"

namespace slider_crank {

// slider_crank.plant: forward dynamics; crank torque and slider force in, q and v out (IDA).
mechsim::Component* createPlant() noexcept;
// slider_crank.ik: slider target (x, ẋ, ẍ) in, q, v, a out (direct feedthrough).
mechsim::Component* createIk() noexcept;
// slider_crank.inverse_dynamics: q, v, a and slider force in, crank torque and pin force out.
mechsim::Component* createInverseDynamics() noexcept;

}  // namespace slider_crank
