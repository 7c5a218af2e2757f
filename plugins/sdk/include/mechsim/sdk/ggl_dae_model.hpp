#pragma once
// Adapts any models/core ConstrainedSystem to the DaeModel a Mechanism hands out: the GGL index-2
// form y = (q, v, λ, s μ), inputs u as the system defines them. Sizes are checked on every call and
// model exceptions become an Outcome, so nothing throws across the plugin boundary.
#include "mechsim/core/ggl_dae.hpp"
#include "mechsim/mechanism.hpp"

namespace mechsim::sdk {

struct GglDaeOptions {
  // s: y holds s μ instead of the GGL multipliers μ. μ is a velocity correction (exact value 0)
  // whose rounding noise in IDA's Newton iteration is ~eps/h² at small steps; an integrator that
  // gives every component one absolute tolerance (as the conformance kit does) converges it only
  // scaled down. 1 leaves y as the GGL form.
  double driftMultiplierScale = 1.0;
};

class GglDaeModel : public mechsim::DaeModel {
 public:
  explicit GglDaeModel(const mechsim::core::ConstrainedSystem& system, GglDaeOptions options = {});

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
  // The Mechanism's joint coordinates are the system's (q, v, v̇) unless a derived class maps them
  // (e.g. rus6: 36 joint angles over 18 crank and rod angles and the platform's pose). The default
  // checks the sizes and copies. May throw.
  virtual void systemState(const mechsim::JointState& joints, Eigen::VectorXd& q, Eigen::VectorXd& v) const;
  virtual void jointStateOf(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& vdot,
                            mechsim::JointState& joints) const;

 private:
  mechsim::Outcome checkSize(const char* call, const char* what, const Eigen::VectorXd& x, int n) const;
  // y with the stored s μ turned back into μ (y itself when s = 1).
  const Eigen::VectorXd& unscaled(const Eigen::VectorXd& y) const;

  const mechsim::core::ConstrainedSystem& system_;
  mechsim::core::GglDae ggl_;
  GglDaeOptions options_;
  mutable Eigen::VectorXd unscaled_;
};

}  // namespace mechsim::sdk
