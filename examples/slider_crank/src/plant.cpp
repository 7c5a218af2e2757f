// slider_crank.plant: integrates the GGL DAE with IDA over each communication step.
//
// Each doStep restarts IDA from consistent values for the (possibly new) inputs, so the state is
// just (q, v) — the bound outputs — and restoreState followed by doStep repeats a step bit for bit.
#include <memory>
#include <optional>

#include "component_support.hpp"
#include "components.hpp"
#include "mechsim/core/dae_integrator.hpp"

namespace slider_crank {

namespace {

class Plant final : public SliderCrankComponent {
 public:
  Plant() : SliderCrankComponent("slider_crank.plant", "slider-crank forward dynamics (GGL index-2 DAE, IDA)") {
    addModelParameters(false);
    addBranchParameter();
    addParameter("initial.x", &initialX_, "m", "slider position at the start time (the slider starts at rest)");
    const auto tau = addInput("crank.tau", &u_[0], "N.m", "crank torque at the pivot");
    const auto force = addInput("slider.force", &u_[1], "N", "external force on the slider along +x");
    std::vector<mechsim::ValueRef> q, v;
    for (int i = 0; i < 3; ++i) {
      q.push_back(addOutput(kCoordinates[i].name, &q_[i], kCoordinates[i].unit, "position", mechsim::sdk::stateOnly));
      v.push_back(addOutput(std::string(kCoordinates[i].name) + "_dot", &v_[i], kCoordinates[i].rateUnit, "velocity",
                            mechsim::sdk::stateOnly));
    }
    addOutput("energy", &energy_, "J", "kinetic + potential energy", mechsim::sdk::stateOnly);
    addPort("effort", mechsim::Causality::input, {tau});
    addPort("load", mechsim::Causality::input, {force});
    addPort("q", mechsim::Causality::output, q);
    addPort("v", mechsim::Causality::output, v);
  }

 private:
  void onEnterInitialization(double tolerance, double, double) override {
    model_.emplace(params_);
    branch();  // validates
    tolerance_ = tolerance > 0.0 ? tolerance : 1e-8;
  }

  void onExitInitialization() override {
    Eigen::Vector3d q, v, a;
    model_->inverseKinematics(initialX_, 0.0, 0.0, branch(), q, v, a);
    q_ = q;
    v_.setZero();
    dae_.emplace(*model_);
    mechsim::core::DaeOptions options;
    options.relativeTolerance = tolerance_;
    // atol far below rtol makes IDA's first step after each restart so small (~1e-11 s) that the
    // index-2 Newton matrix is numerically singular; positions and velocities are O(1) here.
    options.absoluteTolerance = tolerance_;
    // IDA's own first-step estimate after a restart shrinks with the speed; fast through the bottom
    // of a free swing (t ≈ 0.21 s from rest) it fell to 1e-21 s, where the index-2 Newton matrix is
    // singular too (IDA_CONV_FAIL). 1 µs is far below any communication step and IDA adapts from it.
    options.initialStepSize = 1e-6;
    ida_ = std::make_unique<mechsim::core::DaeIntegrator>(
        dae_->size(),
        [this](double t, mechsim::core::ConstVectorRef y, mechsim::core::ConstVectorRef yp, mechsim::core::VectorRef r) {
          dae_->residual(t, y, yp, u_, r);
        },
        dae_->differentialIds(), options);
    energy_ = model_->energy(q_, v_);
  }

  void step(double t, double h) override {
    dae_->consistentValues(t, q_, v_, u_, y_, yp_);
    ida_->reinitialize(t, y_, yp_);
    ida_->advanceTo(t + h);
    q_ = ida_->y().head<3>();
    v_ = ida_->y().segment<3>(3);
    energy_ = model_->energy(q_, v_);
  }

  double initialX_ = 0.3;
  double tolerance_ = 1e-8;
  Eigen::Vector2d u_ = Eigen::Vector2d::Zero();
  Eigen::Vector3d q_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero();
  double energy_ = 0.0;
  std::optional<SliderCrank> model_;
  std::optional<mechsim::core::GglDae> dae_;
  std::unique_ptr<mechsim::core::DaeIntegrator> ida_;
  Eigen::VectorXd y_, yp_;  // scratch for the consistent values, reused every step
};

}  // namespace

mechsim::Component* createPlant() noexcept {
  try {
    return new Plant();
  } catch (...) {
    return nullptr;
  }
}

}  // namespace slider_crank
