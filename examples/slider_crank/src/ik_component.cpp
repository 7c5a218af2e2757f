// slider_crank.ik: the mechanism's closed-form IK as a feedthrough component.
#include <optional>

#include "component_support.hpp"
#include "components.hpp"

namespace slider_crank {

namespace {

class Ik final : public SliderCrankComponent {
 public:
  Ik() : SliderCrankComponent("slider_crank.ik", "slider-crank inverse kinematics: slider target to q, v, a") {
    addModelParameters(true);
    addBranchParameter();
    const std::vector<mechsim::ValueRef> target = {
        addInput("target.x", &target_[0], "m", "slider position"),
        addInput("target.x_dot", &target_[1], "m/s", "slider velocity"),
        addInput("target.x_ddot", &target_[2], "m/s2", "slider acceleration")};
    std::vector<mechsim::ValueRef> q, v, a;
    for (int i = 0; i < 3; ++i) {
      const std::string name = kCoordinates[i].name;
      q.push_back(addOutput(name, &q_[i], kCoordinates[i].unit, "position", mechsim::sdk::dependsOn(target)));
      v.push_back(
          addOutput(name + "_dot", &v_[i], kCoordinates[i].rateUnit, "velocity", mechsim::sdk::dependsOn(target)));
      a.push_back(addOutput(name + "_ddot", &a_[i], kCoordinates[i].accelerationUnit, "acceleration",
                            mechsim::sdk::dependsOn(target)));
    }
    addPort("target", mechsim::Causality::input, target);
    addPort("q", mechsim::Causality::output, q);
    addPort("v", mechsim::Causality::output, v);
    addPort("a", mechsim::Causality::output, a);
  }

 private:
  void onEnterInitialization(double, double, double) override {
    model_.emplace(params_);
    branch();
  }
  void evaluateOutputs() override {
    model_->inverseKinematics(target_[0], target_[1], target_[2], branch(), q_, v_, a_);
  }
  void step(double, double) override {}  // stateless: outputs follow the inputs

  double target_[3] = {0.3, 0.0, 0.0};
  Eigen::Vector3d q_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero(), a_ = Eigen::Vector3d::Zero();
  std::optional<SliderCrank> model_;
};

}  // namespace

mechsim::Component* createIk() noexcept {
  try {
    return new Ik();
  } catch (...) {
    return nullptr;
  }
}

}  // namespace slider_crank
