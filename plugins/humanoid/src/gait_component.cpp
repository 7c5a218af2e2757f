#include "mechsim/humanoid_plugin/gait_component.hpp"

#include <string>

#include "mechsim/core/error.hpp"
#include "mechsim/humanoid/balance.hpp"

namespace mechsim::humanoid_plugin {

namespace {

constexpr std::int64_t kMaxSteps = 999;

}  // namespace

GaitComponent::GaitComponent() : HumanoidComponent(kKind, kDescription) {
  declareModelParameters();
  asEnumeration(addParameter("gait.mode", &mode_, "gait variant (humanoid.md §9)"),
                {{"R1", 0, "consistent steps of gait.step_time (default)"}, {"R0", 1, "literal, on [0, T]"}});
  addParameter("gait.T", &p_.T, "s", "thesis half cycle T (Table 3.3.1)");
  addParameter("gait.step_time", &p_.stepTime, "s", "R1 step duration T_s");
  addParameter("gait.n_steps", &nSteps_, "R1 number of steps (0..999)");
  addParameter("gait.x_h0", &p_.xh0, "m", "IPM x_h(0) (Table 3.3.1)");
  addParameter("gait.z_h", &p_.zh, "m", "IPM height z_h (Table 3.3.1)");
  addParameter("gait.l_s", &p_.ls, "m", "stride length l_s (Table 3.3.1)");
  addParameter("gait.h_f", &p_.hf, "m", "maximum foot height h_f (Table 3.3.1)");
  asEnumeration(addParameter("gait.datum", &datum_, "height datum of z_h"),
                {{"A1", 0, "z_h above the stance ankle"}, {"A2", 1, "z_h above the ground"}});
  asEnumeration(addParameter("gait.swing_x_reference", &swingReference_, "frame of the swing ankle's x amplitude"),
                {{"world", 0, "world (default)"}, {"pelvis", 1, "pelvis (thesis amplitude)"}});
  asEnumeration(addParameter("gait.first_swing", &firstSwing_, "the leg that swings first"),
                {{"right", 0, "right leg (thesis)"}, {"left", 1, "left leg"}});
  addParameter("gait.lateral_half_width", &p_.lateralHalfWidth, "m", "lateral foothold offset");
  addParameter("gait.sway_pivot", &p_.swayPivot, "m", "lateral IPM pivot A (0 = planar thesis gait); ignored if balanced");
  addParameter("gait.balanced", &balanced_, "true: search the sway pivot that keeps the ZMP in the stance sole");
  addOutput("gait.sway_pivot_used", &swayPivot_, "m", "the lateral sway pivot in use", sdk::stateOnly);
  declareFrame("pelvis", "pelvis", Causality::output, pelvis_, "pelvis point c");
  declareFrame("left.foot", "left.foot", Causality::output, foot_[0], "left ankle centre, toes frame");
  declareFrame("right.foot", "right.foot", Causality::output, foot_[1], "right ankle centre, toes frame");
  addPort("stance", Causality::output,
          {addOutput("left.stance", &stance_[0], "true while the left foot is the stance foot", sdk::stateOnly),
           addOutput("right.stance", &stance_[1], "true while the right foot is the stance foot", sdk::stateOnly)});
  addOutput("step", &step_, "step index k", sdk::stateOnly);
}

void GaitComponent::onEnterInitialization(double, double, double) {
  const humanoid::HumanoidParameters model = modelParameters();
  // The Enumerations hold one of their items (setInt64 admits no other value).
  p_.mode = mode_ == 0 ? humanoid::GaitMode::R1 : humanoid::GaitMode::R0;
  p_.datum = datum_ == 0 ? humanoid::GaitDatum::A1 : humanoid::GaitDatum::A2;
  p_.swingReference = swingReference_ == 0 ? humanoid::SwingReference::world : humanoid::SwingReference::pelvis;
  p_.firstSwing = firstSwing_ == 0 ? humanoid::Side::right : humanoid::Side::left;
  if (nSteps_ < 0 || nSteps_ > kMaxSteps)
    throw core::InvalidInputError("parameter 'gait.n_steps' must be in [0, " + std::to_string(kMaxSteps) + "], got " +
                                  std::to_string(nSteps_));
  p_.nSteps = static_cast<int>(nSteps_);
  p_.gravity = model.gravity;
  p_.ankleHeight = model.z1110 + model.z1312;
  if (balanced_) {
    if (p_.mode != humanoid::GaitMode::R1) throw core::InvalidInputError("gait.balanced needs gait.mode = R1");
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
    stance_[i] = g.stance[i];
  }
  step_ = g.step;
}

}  // namespace mechsim::humanoid_plugin
