// slider_crank.inverse_dynamics: crank torque (and pin force) for a commanded q, v, a.
#include <optional>

#include "component_support.hpp"
#include "components.hpp"

namespace slider_crank {

namespace {

class InverseDynamics final : public SliderCrankComponent {
 public:
  InverseDynamics()
      : SliderCrankComponent("slider_crank.inverse_dynamics", "slider-crank inverse dynamics: q, v, a to crank torque") {
    // Start at rest in the middle of the stroke, so the start values are a consistent state.
    Eigen::Vector3d v, a;
    SliderCrank(params_).inverseKinematics(0.3, 0.0, 0.0, CrankBranch::above, q_, v, a);
    addModelParameters(false);
    std::vector<mechsim::ValueRef> q, vs, as;
    for (int i = 0; i < 3; ++i) {
      const std::string name = kCoordinates[i].name;
      q.push_back(addInput(name, &q_[i], kCoordinates[i].unit, "position"));
      vs.push_back(addInput(name + "_dot", &v_[i], kCoordinates[i].rateUnit, "velocity"));
      as.push_back(addInput(name + "_ddot", &a_[i], kCoordinates[i].accelerationUnit, "commanded acceleration"));
    }
    const auto force = addInput("slider.force", &force_, "N", "external force on the slider along +x");
    const auto inputs = allInputs();
    const auto tau = addOutput("crank.tau", &torque_, "N.m", "crank torque", mechsim::sdk::dependsOn(inputs));
    const std::vector<mechsim::ValueRef> pin = {
        addOutput("pin.fx", &pin_[0], "N", "force of the slider on the rod at B, x", mechsim::sdk::dependsOn(inputs)),
        addOutput("pin.fz", &pin_[1], "N", "force of the slider on the rod at B, z", mechsim::sdk::dependsOn(inputs))};
    addPort("q", mechsim::Causality::input, q);
    addPort("v", mechsim::Causality::input, vs);
    addPort("a", mechsim::Causality::input, as);
    addPort("load", mechsim::Causality::input, {force});
    addPort("effort", mechsim::Causality::output, {tau});
    addPort("reaction", mechsim::Causality::output, pin);
  }

 private:
  void onEnterInitialization(double, double, double) override { model_.emplace(params_); }
  void evaluateOutputs() override { model_->inverseDynamics(q_, v_, a_, force_, torque_, pin_); }
  void step(double, double) override {}  // stateless

  Eigen::Vector3d q_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero(), a_ = Eigen::Vector3d::Zero();
  double force_ = 0.0, torque_ = 0.0;
  Eigen::Vector2d pin_ = Eigen::Vector2d::Zero();
  std::optional<SliderCrank> model_;
};

}  // namespace

mechsim::Component* createInverseDynamics() noexcept {
  try {
    return new InverseDynamics();
  } catch (...) {
    return nullptr;
  }
}

}  // namespace slider_crank
