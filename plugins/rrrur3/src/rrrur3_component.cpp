#include "mechsim/rrrur3_plugin/rrrur3_component.hpp"

#include <cmath>

#include "mechsim/core/error.hpp"
#include "mechsim/rrrur3/thesis_trajectory.hpp"
#include "mechsim/rrrur3_plugin/parameter_table.hpp"

namespace mechsim::rrrur3_plugin {

namespace {
const char* kJointSuffix[rrrur3::kChainJoints] = {"54", "76", "98", "1110", "1211", "1413"};
const char* kTaskNames[6] = {"x", "y", "z", "alpha", "beta", "gamma"};
const char* kLoadNames[6] = {"fx", "fy", "fz", "mx", "my", "mz"};
}  // namespace

std::string jointName(int chain, int joint, const char* prefix) {
  return "chain" + std::to_string(chain + 1) + "." + prefix + kJointSuffix[joint];
}

std::string torqueName(int index) {
  return "chain" + std::to_string(index / 2 + 1) + (index % 2 ? ".tau98" : ".tau76");
}

Rrrur3Component::Rrrur3Component(std::string kind, std::string description)
    : sdk::ComponentBase(std::move(kind), std::move(description)), parameters_(parameterTable(), parameterSets()) {
  // Start values: the thesis start pose, at rest (a pose every chain reaches on code 0).
  Eigen::Map<Vector6d>(task_.data()) = rrrur3::thesisStartPose();
}

void Rrrur3Component::declareModelParameters() { parameters_.declare(*this, "named parameter set (rrrur3.md §4.3)"); }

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
  const rrrur3::Parameters p = parameters_.resolve(*this);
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
