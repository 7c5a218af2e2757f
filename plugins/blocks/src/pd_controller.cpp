#include "mechsim/blocks/pd_controller.hpp"

#include <sstream>

#include "mechsim/core/error.hpp"

namespace mechsim::blocks {

namespace {

std::string element(const char* name, std::size_t i) { return std::string(name) + "[" + std::to_string(i + 1) + "]"; }

void requireNonNegative(const std::string& name, double value) {
  if (value >= 0.0) return;
  std::ostringstream os;
  os << "parameter '" << name << "' must be >= 0, got " << value;
  throw core::InvalidInputError(os.str());
}

}  // namespace

PdController::PdController(int width)
    : ComponentBase(kindName(width), "PD law with feedforward a_cmd = a_d + Kd (v_d - v) + Kp (x_d - x), " +
                                         std::to_string(width) + " channels"),
      width_(static_cast<std::size_t>(width)),
      kpChannel_(width_, 0.0),
      kdChannel_(width_, 0.0),
      xd_(width_, 0.0),
      vd_(width_, 0.0),
      ad_(width_, 0.0),
      x_(width_, 0.0),
      v_(width_, 0.0),
      aCmd_(width_, 0.0) {
  // The vectors are sized once above: the variable table binds to their elements.
  addParameter("kp", &kp_, "1/s2", "position gain common to every channel (>= 0)");
  addParameter("kd", &kd_, "1/s", "velocity gain common to every channel (>= 0)");
  for (std::size_t i = 0; i < width_; ++i)
    addParameter(element("kp", i), &kpChannel_[i], "1/s2", "position gain added to kp on this channel (>= 0)");
  for (std::size_t i = 0; i < width_; ++i)
    addParameter(element("kd", i), &kdChannel_[i], "1/s", "velocity gain added to kd on this channel (>= 0)");

  struct InputPort {
    const char* name;
    std::vector<double>* storage;
    const char* unit;
    const char* description;
  };
  const InputPort inputs[] = {{"x_d", &xd_, "1", "desired position"},
                              {"v_d", &vd_, "1/s", "desired velocity"},
                              {"a_d", &ad_, "1/s2", "desired acceleration (feedforward)"},
                              {"x", &x_, "1", "measured position"},
                              {"v", &v_, "1/s", "measured velocity"}};
  std::vector<std::vector<ValueRef>> channelInputs(width_);
  for (const InputPort& port : inputs) {
    std::vector<ValueRef> elements;
    for (std::size_t i = 0; i < width_; ++i) {
      elements.push_back(addInput(element(port.name, i), &(*port.storage)[i], port.unit, port.description));
      channelInputs[i].push_back(elements.back());
    }
    addPort(port.name, Causality::input, elements);
  }
  // Each command depends at the same instant on its own channel's five inputs.
  std::vector<ValueRef> commands;
  for (std::size_t i = 0; i < width_; ++i)
    commands.push_back(
        addOutput(element("a_cmd", i), &aCmd_[i], "1/s2", "commanded acceleration", sdk::dependsOn(channelInputs[i])));
  addPort("a_cmd", Causality::output, commands);
}

void PdController::onEnterInitialization(double, double, double) {
  requireNonNegative("kp", kp_);
  requireNonNegative("kd", kd_);
  for (std::size_t i = 0; i < width_; ++i) {
    requireNonNegative(element("kp", i), kpChannel_[i]);
    requireNonNegative(element("kd", i), kdChannel_[i]);
  }
}

void PdController::evaluateOutputs() {
  for (std::size_t i = 0; i < width_; ++i)
    aCmd_[i] = ad_[i] + (kd_ + kdChannel_[i]) * (vd_[i] - v_[i]) + (kp_ + kpChannel_[i]) * (xd_[i] - x_[i]);
}

}  // namespace mechsim::blocks
