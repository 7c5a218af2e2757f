#pragma once
// Adapts any models/core ConstrainedSystem to the DaeModel a Mechanism hands out: the GGL index-2
// form y = (q, v, λ, μ), inputs u as the system defines them. Sizes are checked on every call and
// model exceptions become an Outcome, so nothing throws across the plugin boundary.
#include "mechsim/core/ggl_dae.hpp"
#include "mechsim/mechanism.hpp"

namespace mechsim::sdk {

class GglDaeModel : public mechsim::DaeModel {
 public:
  explicit GglDaeModel(const mechsim::core::ConstrainedSystem& system) : system_(system), ggl_(system) {}

  int size() const noexcept override { return ggl_.size(); }
  int inputSize() const noexcept override { return system_.inputSize(); }
  Eigen::VectorXd differentialIds() const override { return ggl_.differentialIds(); }
  mechsim::Outcome residual(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, const Eigen::VectorXd& u,
                            Eigen::VectorXd& r) const noexcept override;
  mechsim::Outcome consistentInitialValues(const mechsim::JointState& joints, const Eigen::VectorXd& u,
                                           Eigen::VectorXd& y, Eigen::VectorXd& yp) const noexcept override;
  mechsim::Outcome jointState(const Eigen::VectorXd& y, const Eigen::VectorXd& yp,
                              mechsim::JointState& joints) const noexcept override;
  double constraintResidual(const Eigen::VectorXd& y) const noexcept override;
  double energy(const Eigen::VectorXd& y) const noexcept override;

  const mechsim::core::GglDae& ggl() const noexcept { return ggl_; }

 protected:
  // Called with the joint state before consistent values are formed, for systems whose constraints
  // are anchored where the motion starts (e.g. a foot welded where it stands). May throw.
  virtual void anchorAt(const mechsim::JointState& /*joints*/) const {}

 private:
  mechsim::Outcome checkSize(const char* call, const char* what, const Eigen::VectorXd& x, int n) const;

  const mechsim::core::ConstrainedSystem& system_;
  mechsim::core::GglDae ggl_;
};

}  // namespace mechsim::sdk
