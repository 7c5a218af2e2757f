#include "mechsim/blocks/quintic_trajectory.hpp"

#include <sstream>
#include <string>

#include "mechsim/core/error.hpp"

namespace mechsim::blocks {

namespace {

constexpr const char* kChannels[6] = {"x", "y", "z", "alpha", "beta", "gamma"};
constexpr const char* kChannelUnits[6] = {"m", "m", "m", "rad", "rad", "rad"};
constexpr const char* kAxes[3] = {"x", "y", "z"};

}  // namespace

QuinticTrajectory::QuinticTrajectory() : ComponentBase(kKind, kDescription) {
  for (int k = 0; k < 6; ++k)
    addParameter(std::string("start.") + kChannels[k], &start_[k], kChannelUnits[k],
                 std::string("start pose, channel ") + kChannels[k]);
  for (int k = 0; k < 6; ++k)
    addParameter(std::string("end.") + kChannels[k], &end_[k], kChannelUnits[k],
                 std::string("end pose, channel ") + kChannels[k]);
  addParameter("start_time", &startTime_, "s", "time at which the motion starts");
  addParameter("duration", &duration_, "s", "duration of the motion (> 0)");

  std::vector<ValueRef> position, velocity, acceleration, angularVelocity, angularAcceleration;
  for (int k = 0; k < 6; ++k) {
    const std::string c = kChannels[k], unit = kChannelUnits[k];
    position.push_back(addOutput("position." + c, &position_[k], unit, "pose, channel " + c, sdk::stateOnly));
    velocity.push_back(addOutput("velocity." + c, &velocity_[k], unit + "/s", "rate of channel " + c, sdk::stateOnly));
    acceleration.push_back(addOutput("acceleration." + c, &acceleration_[k], unit + "/s2",
                                     "second derivative of channel " + c, sdk::stateOnly));
  }
  for (int k = 0; k < 3; ++k) {
    const std::string a = kAxes[k];
    angularVelocity.push_back(addOutput("angular_velocity." + a, &angularVelocity_[k], "rad/s",
                                        "world-frame angular velocity of the Z-Y-Z angle path, " + a, sdk::stateOnly));
    angularAcceleration.push_back(addOutput("angular_acceleration." + a, &angularAcceleration_[k], "rad/s2",
                                            "world-frame angular acceleration of the Z-Y-Z angle path, " + a,
                                            sdk::stateOnly));
  }
  addPort("position", Causality::output, position);
  addPort("velocity", Causality::output, velocity);
  addPort("acceleration", Causality::output, acceleration);
  addPort("angular_velocity", Causality::output, angularVelocity);
  addPort("angular_acceleration", Causality::output, angularAcceleration);
}

void QuinticTrajectory::onEnterInitialization(double, double, double) {
  if (!(duration_ > 0.0)) {
    std::ostringstream os;
    os << "parameter 'duration' must be > 0 s, got " << duration_;
    throw core::InvalidInputError(os.str());
  }
  trajectory_.emplace(start_, end_, startTime_, duration_);
}

void QuinticTrajectory::evaluateOutputs() {
  const core::PoseTrajectoryPoint p = trajectory_->at(time());
  position_ = p.position;
  velocity_ = p.velocity;
  acceleration_ = p.acceleration;
  angularVelocity_ = p.angularVelocity;
  angularAcceleration_ = p.angularAcceleration;
}

}  // namespace mechsim::blocks
