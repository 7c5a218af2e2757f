#pragma once
// The slider-crank as a mechsim::Mechanism: task coordinate slider.x, one actuated effort
// (crank.tau), one external load (slider.force), one assembly branch ("crank": 0 above, 1 below).
#include <memory>

#include "mechsim/sdk/ggl_dae_model.hpp"
#include "mechsim/mechanism.hpp"
#include "slider_crank.hpp"

namespace slider_crank {

class SliderCrankMechanism final : public mechsim::Mechanism {
 public:
  SliderCrankMechanism();

  const mechsim::MechanismDescription& description() const noexcept override { return description_; }
  mechsim::Outcome useParameterSet(const std::string& name) noexcept override;
  mechsim::Outcome setParameter(const std::string& name, double value) noexcept override;
  mechsim::Outcome inverseKinematics(const mechsim::TaskState& task, const mechsim::Branch& branch,
                                     mechsim::JointState& joints) noexcept override;
  mechsim::Outcome forwardKinematics(const mechsim::JointState& joints, mechsim::TaskState& task) noexcept override;
  mechsim::Outcome inverseDynamics(const mechsim::JointState& joints, const Eigen::VectorXd& externalLoad,
                                   mechsim::Efforts& efforts) noexcept override;
  mechsim::Outcome forwardDynamics(const mechsim::JointState& joints, const Eigen::VectorXd& actuated,
                                   const Eigen::VectorXd& externalLoad, Eigen::VectorXd& a) noexcept override;
  mechsim::Outcome energy(const mechsim::JointState& joints, double& value) noexcept override;
  const mechsim::DaeModel* dae() noexcept override { return dae_.get(); }
  const mechsim::VisualDescription& visuals() const noexcept override { return visuals_; }
  mechsim::Outcome bodyPoses(const mechsim::JointState& joints, std::vector<mechsim::BodyPose>& poses) noexcept override;
  std::vector<mechsim::TaskState> samples() const override;
  int rejectedSamples() const noexcept override { return 2; }

 private:
  // Rebuilds the model (and its DAE) for new parameters; throws if they are invalid.
  void rebuild(const Parameters& p);

  mechsim::MechanismDescription description_;
  std::unique_ptr<SliderCrank> model_;
  std::unique_ptr<mechsim::sdk::GglDaeModel> dae_;
  mechsim::VisualDescription visuals_;
};

// Reads the "crank" branch: empty means above; throws InvalidInputError for anything but 0 or 1.
CrankBranch crankBranch(const mechsim::Branch& branch);

}  // namespace slider_crank
