#pragma once
// controller.pd<N>: the vector PD law with feedforward
//   a_cmd = a_d + Kd (v_d − v) + Kp (x_d − x)
// on N independent channels. The width is part of the kind (a component's variable table is fixed
// when it is created, and port widths must match the ports they connect to), so the plugin offers
// one kind per width in kPdWidths. Channel i's gains are kp + kp[i] and kd + kd[i]: set the scalar
// for a common gain, the per-channel ones for individual gains.
#include <array>
#include <string>
#include <vector>

#include "mechsim/sdk/component_base.hpp"

namespace mechsim::blocks {

// 1: a scalar loop; 3: a point; 6: a pose or the six actuators of rus6 and rrrur3; 12, 18: the
// leg/chain joints of rrrur3; 22: the actuated joints of the humanoid; 28: its coordinates; 36: all
// joints of rus6.
inline constexpr std::array<int, 9> kPdWidths = {1, 2, 3, 6, 12, 18, 22, 28, 36};

class PdController : public sdk::ComponentBase {
 public:
  // width must be one of kPdWidths (the plugin only creates those).
  explicit PdController(int width);
  static std::string kindName(int width) { return "controller.pd" + std::to_string(width); }

 private:
  // Refuses gains that are negative (the parameter is named in the message).
  void onEnterInitialization(double tolerance, double startTime, double stopTime) override;
  void evaluateOutputs() override;
  void step(double, double) override {}  // stateless: pure feedthrough

  std::size_t width_;
  double kp_ = 0.0, kd_ = 0.0;
  std::vector<double> kpChannel_, kdChannel_;
  std::vector<double> xd_, vd_, ad_, x_, v_, aCmd_;
};

}  // namespace mechsim::blocks
