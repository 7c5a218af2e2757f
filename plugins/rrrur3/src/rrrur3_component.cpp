#include "mechsim/rrrur3_plugin/rrrur3_component.hpp"

#include <cmath>

#include "mechsim/core/error.hpp"
#include "mechsim/rrrur3/thesis_trajectory.hpp"

namespace mechsim::rrrur3_plugin {

namespace {
const char* kJointSuffix[rrrur3::kChainJoints] = {"54", "76", "98", "1110", "1211", "1413"};
const char* kTaskNames[6] = {"x", "y", "z", "alpha", "beta", "gamma"};
const char* kLoadNames[6] = {"fx", "fy", "fz", "mx", "my", "mz"};
// The chain-wide model parameters exposed on components (chain-specific overrides stay in the
// Mechanism contract's setParameter).
const std::vector<std::string> kModelParameters = {
    "h21", "beta32", "h43", "h65", "h87", "h109", "h1312", "h1514", "beta1716", "m1", "m2", "m3", "m4",
    "xG1", "yG1", "zG1", "xG2", "yG2", "zG2", "xG3", "yG3", "zG3", "xG4", "yG4", "zG4", "link_radius",
    "m5", "xG5", "yG5", "zG5", "g"};
// The model's on/off options (rrrur3.md §4.2), Booleans declared right after the Float64 parameters.
const char* kModelOptions[3] = {"thesis_z57", "platform_cog_at_centre", "fe_world_fixed"};
}  // namespace

std::string jointName(int chain, int joint, const char* prefix) {
  return "chain" + std::to_string(chain + 1) + "." + prefix + kJointSuffix[joint];
}

std::string torqueName(int index) {
  return "chain" + std::to_string(index / 2 + 1) + (index % 2 ? ".tau98" : ".tau76");
}

Rrrur3Component::Rrrur3Component(std::string kind, std::string description)
    : sdk::ComponentBase(std::move(kind), std::move(description)) {
  // Start values: the thesis start pose, at rest (a pose every chain reaches on code 0).
  Eigen::Map<Vector6d>(task_.data()) = rrrur3::thesisStartPose();
}

void Rrrur3Component::declareModelParameters() {
  asEnumeration(addParameter("parameter_set", &parameterSet_,
                             "named parameter set: default (rrrur3.md §4.3), thesis (printed z57, G5 at centre)"),
                itemsNamed(rrrur3::Parameters::setNames()));
  const rrrur3::Parameters defaults = rrrur3::Parameters::named("default");
  parameterNames_ = kModelParameters;
  parameterValues_.resize(parameterNames_.size());  // sized once: variables bind to its elements
  for (std::size_t k = 0; k < parameterNames_.size(); ++k) {
    parameterValues_[k] = defaults.get(parameterNames_[k]);
    parameterRefs_.push_back(addParameter(parameterNames_[k], &parameterValues_[k], rrrur3::Parameters::unit(parameterNames_[k]),
                                          "rrrur3 model parameter (docs/mechanisms/rrrur3.md §4), all chains; "
                                          "overrides the chosen set when set"));
  }
  for (std::size_t k = 0; k < options_.size(); ++k) {
    options_[k] = defaults.get(kModelOptions[k]) != 0.0;
    optionRefs_[k] = addParameter(kModelOptions[k], &options_[k],
                                  "rrrur3 model option (docs/mechanisms/rrrur3.md §4.2), all chains; "
                                  "overrides the chosen set when set");
  }
}

void Rrrur3Component::declareBranchCodes() {
  for (int i = 0; i < rrrur3::kChains; ++i)
    addParameter("chain" + std::to_string(i + 1) + ".code", &codes_[i],
                 "assembly branch code 4 b_A + 2 b_U + b_E (0..7, rrrur3.md §5.2), default 0");
}

void Rrrur3Component::declareTaskInputs() {
  const char* ports[3] = {"pose", "velocity", "acceleration"};
  const char* units[3][2] = {{"m", "rad"}, {"m/s", "rad/s"}, {"m/s2", "rad/s2"}};
  for (int p = 0; p < 3; ++p) {
    std::vector<ValueRef> refs;
    for (int c = 0; c < 6; ++c)
      refs.push_back(addInput(std::string(ports[p]) + "." + kTaskNames[c], &task_[6 * p + c], units[p][c >= 3],
                              "desired platform task coordinate (Z-Y-Z angles alpha, beta, gamma = phi, theta, psi)"));
    addPort(ports[p], Causality::input, refs);
    taskInputRefs_.insert(taskInputRefs_.end(), refs.begin(), refs.end());
  }
}

void Rrrur3Component::declareExternalLoad() {
  std::vector<ValueRef> refs;
  for (int c = 0; c < 6; ++c)
    refs.push_back(addInput(std::string("fe.") + kLoadNames[c], &fe_[c], c < 3 ? "N" : "N.m",
                            "external platform load at P, frame 17 (frame 0 with fe_world_fixed); thesis: fz = 2, mz = 0.5"));
  addPort("external_load", Causality::input, refs);
}

void Rrrur3Component::buildModel() {
  // parameter_set is an Enumeration of the set names: setInt64 admits only its items.
  rrrur3::Parameters p = rrrur3::Parameters::named(rrrur3::Parameters::setNames()[static_cast<std::size_t>(parameterSet_)]);
  for (std::size_t k = 0; k < parameterNames_.size(); ++k)
    if (isExplicitlySet(parameterRefs_[k])) p.set(parameterNames_[k], parameterValues_[k]);
  for (std::size_t k = 0; k < options_.size(); ++k)
    if (isExplicitlySet(optionRefs_[k])) p.set(kModelOptions[k], options_[k] ? 1.0 : 0.0);
  for (int i = 0; i < rrrur3::kChains; ++i)
    if (!(codes_[i] >= 0 && codes_[i] <= 7))
      throw core::InvalidInputError("parameter 'chain" + std::to_string(i + 1) + ".code' must be 0..7");
  model_ = std::make_unique<rrrur3::Model>(p);
}

rrrur3::BranchCodes Rrrur3Component::codes() const {
  return {static_cast<int>(codes_[0]), static_cast<int>(codes_[1]), static_cast<int>(codes_[2])};
}

rrrur3::PlatformMotion Rrrur3Component::desiredMotion() const {
  const Eigen::Map<const Vector6d> pose(task_.data()), velocity(task_.data() + 6), acceleration(task_.data() + 12);
  return rrrur3::motionFromTask(pose, velocity, acceleration);
}

}  // namespace mechsim::rrrur3_plugin
