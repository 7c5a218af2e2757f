#pragma once
// Forward dynamics of the humanoid (humanoid.md §11): the GGL DAE of HumanoidSystem integrated by the core
// DaeIntegrator (IDA), with the stance foot welded and the support switched at every step boundary
// t_k = k · contact.step_time: the integration stops exactly at t_k, the new stance foot is welded
// where it is, the velocity is projected in the kinetic metric (a perfectly plastic impact of the
// landing foot), and the DAE is re-initialised from consistent values (KKT accelerations, μ = 0).
//
// y = [q (29); ν (28); λ (nc); μ (nc)] (core::GglDae order), nc = 6 + locked toes in contact.
#include <functional>
#include <memory>
#include <vector>

#include "mechsim/core/dae_integrator.hpp"
#include "mechsim/humanoid/humanoid_system.hpp"

namespace mechsim::humanoid {

enum class ContactMode { alternating, none };

struct ForwardDynamicsOptions {
  double rtol = 1e-8, atol = 1e-10;   // fd.rtol, fd.atol (q and ν)
  double multiplierTolerance = 1.0;   // λ, μ: outside the error test, loose in the Newton test
  ContactMode contact = ContactMode::alternating;  // contact.mode
  double stepTime = 0.5;              // contact.step_time
  Side firstStance = Side::left;      // contact.first_stance
  double initialStepSize = 1e-5;      // s; IDA's own first guess can be ~1e-11 s (singular Newton matrix)
  double jacobianReuseCjChange = 0.25;  // fd.jacobian_reuse (core::DaeOptions; the plant's default is 0.9)
  double newtonConvergenceCoefficient = 0.01;  // core::DaeOptions
};

// What happened at a support exchange (humanoid.md §11.4 item 6).
struct ImpactReport {
  double time = 0.0;
  Side stance = Side::left;          // the new stance foot
  double impactVelocity = 0.0;       // |J_c ν⁻| (m/s and rad/s rows together)
  double kineticEnergyLoss = 0.0;    // E_kin(ν⁻) − E_kin(ν⁺) ≥ 0
};

class HumanoidForwardDynamics {
 public:
  using InputFunction = std::function<void(double t, Eigen::VectorXd& u)>;

  HumanoidForwardDynamics(const HumanoidModel& model, ForwardDynamicsOptions options = {});
  ~HumanoidForwardDynamics();

  // Starts at t0 from (q, ν) projected onto the constraints: the quaternion normalised, each locked
  // toe set to its lock value, the stance foot of the schedule welded at its (resulting) pose, and ν
  // projected in the kinetic metric onto J_c ν = 0 as at a support exchange. initialProjection()
  // says how far the given state was from consistent.
  void initialize(double t0, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& u);
  // Holds u from now on. IDA continues: a held input only changes the residual.
  void setInput(const Eigen::VectorXd& u);
  // u(t) evaluated inside the residual (for inverse → forward round trips); replaces the held u.
  void setInputFunction(InputFunction f);
  // Integrates to t, switching the support at every step boundary on the way.
  void advanceTo(double t);

  double time() const;
  Eigen::VectorXd q() const;
  Eigen::VectorXd v() const;
  Eigen::VectorXd vdot() const;
  Eigen::VectorXd lambda() const;  // constraint forces (nc)
  std::optional<Side> stance() const { return system_.stance(); }
  const HumanoidSystem& system() const noexcept { return system_; }
  const std::vector<ImpactReport>& impacts() const noexcept { return impacts_; }
  // The projection of the initial state: impactVelocity = |J_c ν0| removed, kineticEnergyLoss its
  // energy; positionCorrection = max |Δq| of the toe locks and the quaternion norm.
  const ImpactReport& initialProjection() const noexcept { return initialProjection_; }
  double initialPositionCorrection() const noexcept { return initialPositionCorrection_; }
  // The constraint forces λ (nc) at the current state under the inputs u: what the weld carries the
  // instant u is applied (λ is algebraic, so it follows u without delay). Leaves the integrator as is.
  Eigen::VectorXd lambdaUnder(const Eigen::VectorXd& u) const;
  // Max-norm of Φ and J_c ν, and total energy, at the current state.
  double constraintResidual() const;
  double energy() const;
  core::DaeStatistics statistics() const;

  // Full state for save/restore: time, the stance and weld target, the impact history, y and y'.
  // Both the saving and the restored run restart IDA from consistent values at their next
  // advanceTo, so the two continue bit-identically.
  std::vector<double> saveState() const;
  void restoreState(const std::vector<double>& state);

 private:
  std::optional<Side> scheduledStance(double t) const;
  void reinitialize(double t, Eigen::VectorXd q, Eigen::VectorXd v);
  void switchSupport();
  // ν projected in the kinetic metric onto J_c(q) ν = 0 for the current support; fills the report.
  Eigen::VectorXd projectVelocity(const Eigen::VectorXd& q, const Eigen::VectorXd& v, ImpactReport& report) const;
  const Eigen::VectorXd& input(double t);

  const HumanoidModel& model_;
  ForwardDynamicsOptions options_;
  HumanoidSystem system_;
  core::GglDae dae_;
  std::unique_ptr<core::DaeIntegrator> ida_;
  Eigen::VectorXd u_, uScratch_;
  InputFunction inputFunction_;
  std::vector<ImpactReport> impacts_;
  ImpactReport initialProjection_;
  double initialPositionCorrection_ = 0.0;
  mutable core::TreeData data_;
  // Restart IDA from consistent values of (q, ν) under the input held at the next advanceTo: after
  // initialize, after a support exchange (the input about to come is that of the new support), saveState and
  // restoreState. Otherwise IDA continues across input changes.
  mutable bool restartPending_ = false;
};

}  // namespace mechsim::humanoid
