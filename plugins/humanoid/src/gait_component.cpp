#include "mechsim/humanoid_plugin/gait_component.hpp"

#include <cmath>

#include "mechsim/core/error.hpp"
#include "mechsim/humanoid/balance.hpp"

namespace mechsim::humanoid_plugin {

namespace {

int choice(const char* name, double value, int count) {
  if (value != std::floor(value) || value < 0 || value >= count)
    throw core::InvalidInputError("parameter '" + std::string(name) + "' must be an integer in [0, " +
                                  std::to_string(count - 1) + "], got " + std::to_string(value));
  return static_cast<int>(value);
}

}  // namespace

GaitComponent::GaitComponent() : HumanoidComponent(kKind, kDescription) {
  declareModelParameters();
  addParameter("gait.mode", &mode_, "1", "0 = R1 (consistent steps of gait.step_time, default), 1 = R0 (literal, [0, T])");
  addParameter("gait.T", &p_.T, "s", "thesis half cycle T (Table 3.3.1)");
  addParameter("gait.step_time", &p_.stepTime, "s", "R1 step duration T_s");
  addParameter("gait.n_steps", &nSteps_, "1", "R1 number of steps");
  addParameter("gait.x_h0", &p_.xh0, "m", "IPM x_h(0) (Table 3.3.1)");
  addParameter("gait.z_h", &p_.zh, "m", "IPM height z_h (Table 3.3.1)");
  addParameter("gait.l_s", &p_.ls, "m", "stride length l_s (Table 3.3.1)");
  addParameter("gait.h_f", &p_.hf, "m", "maximum foot height h_f (Table 3.3.1)");
  addParameter("gait.datum", &datum_, "1", "0 = A1 (z_h above the stance ankle), 1 = A2 (z_h above the ground)");
  addParameter("gait.swing_x_reference", &swingReference_, "1", "0 = world (default), 1 = pelvis (thesis amplitude)");
  addParameter("gait.first_swing", &firstSwing_, "1", "0 = right leg swings first (thesis), 1 = left");
  addParameter("gait.lateral_half_width", &p_.lateralHalfWidth, "m", "lateral foothold offset");
  addParameter("gait.sway_pivot", &p_.swayPivot, "m", "lateral IPM pivot A (0 = planar thesis gait); ignored if balanced");
  addParameter("gait.balanced", &balanced_, "1", "1 = search the sway pivot that keeps the ZMP in the stance sole");
  addOutput("gait.sway_pivot_used", &swayPivot_, "m", "the lateral sway pivot in use");
  declareFrame("pelvis", "pelvis", Causality::output, pelvis_, "pelvis point c");
  declareFrame("left.foot", "left.foot", Causality::output, foot_[0], "left ankle centre, toes frame");
  declareFrame("right.foot", "right.foot", Causality::output, foot_[1], "right ankle centre, toes frame");
  addPort("stance", Causality::output,
          {addOutput("left.stance", &stance_[0], "1", "1 while the left foot is the stance foot"),
           addOutput("right.stance", &stance_[1], "1", "1 while the right foot is the stance foot")});
  addOutput("step", &step_, "1", "step index k");
}

void GaitComponent::onEnterInitialization(double, double, double) {
  const humanoid::HumanoidParameters model = modelParameters();
  p_.mode = choice("gait.mode", mode_, 2) == 0 ? humanoid::GaitMode::R1 : humanoid::GaitMode::R0;
  p_.datum = choice("gait.datum", datum_, 2) == 0 ? humanoid::GaitDatum::A1 : humanoid::GaitDatum::A2;
  p_.swingReference = choice("gait.swing_x_reference", swingReference_, 2) == 0 ? humanoid::SwingReference::world
                                                                                  : humanoid::SwingReference::pelvis;
  p_.firstSwing = choice("gait.first_swing", firstSwing_, 2) == 0 ? humanoid::Side::right : humanoid::Side::left;
  p_.nSteps = choice("gait.n_steps", nSteps_, 1000);
  p_.gravity = model.gravity;
  p_.ankleHeight = model.z1110 + model.z1312;
  if (choice("gait.balanced", balanced_, 2) == 1) {
    if (p_.mode != humanoid::GaitMode::R1) throw core::InvalidInputError("gait.balanced needs gait.mode = 0 (R1)");
    p_.swayPivot = humanoid::balancedSwayPivot(humanoid::HumanoidModel(model), p_);
  }
  swayPivot_ = p_.swayPivot;
  gait_ = std::make_unique<humanoid::Gait>(p_);
}

void GaitComponent::evaluateOutputs() {
  const humanoid::GaitSample g = gait_->sample(time());
  fromMotion(g.pelvis, pelvis_);
  for (int i = 0; i < 2; ++i) {
    fromMotion(g.ankle[i], foot_[i]);
    stance_[i] = g.stance[i] ? 1.0 : 0.0;
  }
  step_ = g.step;
}

}  // namespace mechsim::humanoid_plugin
