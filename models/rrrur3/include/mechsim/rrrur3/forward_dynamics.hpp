#pragma once
// Forward dynamics (rrrur3.md §8): the 18 joint coordinates of the three open chains with platform
// shares, closed by 12 loop constraints, as a core::ConstrainedSystem for the GGL index-2 DAE;
// and Plant, which integrates it with core::DaeIntegrator from consistent initial values (rrrur3.md §8.5).
#include <memory>

#include "mechsim/core/dae_integrator.hpp"
#include "mechsim/core/ggl_dae.hpp"
#include "mechsim/rrrur3/closed_loop.hpp"

namespace mechsim::rrrur3 {

// y = (q, v, λ, μ) ∈ R⁶⁰; inputs u = (τ76, τ98) per chain; F_e is held as a parameter.
// Not thread-safe (frame cache and tree scratch): one instance per integrator and thread.
class ClosedLoopSystem final : public core::ConstrainedSystem {
 public:
  explicit ClosedLoopSystem(const Model& model, const PlatformShares& shares = kEqualShares);
  void setExternalLoad(const Vector6d& fe) { fe_ = fe; }
  const Vector6d& externalLoad() const noexcept { return fe_; }

  int positionSize() const override { return kChains * kChainJoints; }
  int velocitySize() const override { return kChains * kChainJoints; }
  int constraintSize() const override { return kConstraints; }
  int inputSize() const override { return 6; }
  void positionRate(core::ConstVectorRef q, core::ConstVectorRef v, core::VectorRef qdot) const override;
  void constraints(core::ConstVectorRef q, core::VectorRef phi) const override;
  void constraintJacobians(core::ConstVectorRef q, Eigen::MatrixXd& phiQ, Eigen::MatrixXd& J) const override;
  void motionResidual(double t, core::ConstVectorRef q, core::ConstVectorRef v, core::ConstVectorRef vdot,
                      core::ConstVectorRef u, core::VectorRef r) const override;
  void inputForces(double t, core::ConstVectorRef q, core::ConstVectorRef v, core::ConstVectorRef u,
                   core::VectorRef Bu) const override;
  void massMatrix(core::ConstVectorRef q, Eigen::MatrixXd& M) const override;
  void jacobianRateTimesVelocity(core::ConstVectorRef q, core::ConstVectorRef v, core::VectorRef jdotV) const override;
  double energy(core::ConstVectorRef q, core::ConstVectorRef v) const override;

  // Platform pose of chain 1's tip.
  PlatformPose platformPose(core::ConstVectorRef q) const;

 private:
  const std::array<ChainFrames, kChains>& framesAt(core::ConstVectorRef q) const;

  const Model& model_;
  OpenChainDynamics chains_;
  Vector6d fe_ = Vector6d::Zero();
  mutable JointVector cachedQ_ = JointVector::Constant(NAN);
  mutable std::array<ChainFrames, kChains> cachedFrames_;
};

// Instantaneous forward dynamics: q̈ (and λ) at a consistent (q, q̇) under τ. Throws
// ParallelSingular at a type-II singularity (reduced matrix rcond < 1e-12).
JointVector forwardAccelerations(const Model& model, const ClosedLoopSystem& system, const JointVector& q,
                                 const JointVector& qd, const Vector6d& tau, ClosureVector* lambda = nullptr);

struct PlantOptions {
  double relativeTolerance = 1e-8;   // rrrur3.md §8.4
  double positionTolerance = 1e-10;  // rad
  // rad/s. The light distal joints' rates are what limits the step (chain 3 joint 6,
  // 1/(rtol |v| + atol) ≈ 1e8 with the 1e-8 first planned in rrrur3.md §8.4). Continuing across
  // the torque jumps, the trocar platform stays within 2.7e-8 m of a run restarted at every jump
  // with either value; 1e-6 takes 1.02 IDA steps per communication step, 1e-8 2.2.
  double velocityTolerance = 1e-6;
  // The multipliers are outside the error test, in the Newton test only. λ (N, N·m): loose, so the
  // Newton test ignores its eps/h² noise. μ (the GGL drift correction, exactly 0): tighter, because
  // a Newton iterate accepted with a reused Jacobian may leave μ off by ~ its tolerance, and μ moves
  // q off the constraints (q̇ = v − Φ_qᵀμ): with 1 the trocar's |Φ| reached 4.6e-8, with 1e-4 it
  // stays below 5.2e-9 (for jacobian_reuse 0.5, 0.75, 0.9). 1e-6 and below made the corrector fail
  // at tiny steps (index-2 rounding) for some reuse settings.
  double multiplierTolerance = 1.0;
  double driftMultiplierTolerance = 1e-4;
  // First step after a (re)start. IDA's own estimate from the tight tolerances is ~1e-14 s, where
  // the index-2 Newton iteration cannot converge on μ.
  double initialStepSize = 1e-5;
  double maxStepSize = 0.0;  // 0: the communication step
  // rrrur3.md §8.4 as written re-initialises IDA consistently whenever τ changes (ZOH inputs jump
  // at every step). A held input only changes the residual, so by default IDA continues across the jump of
  // q̈ and λ (core::DaeIntegrator::continueAcrossJump): on the trocar 1.02 instead of 10 IDA steps
  // per communication step, the platform within 2.7e-8 m of the restarted run.
  bool restartOnInputChange = false;
  double jacobianReuseCjChange = 0.25;  // core::DaeOptions::jacobianReuseCjChange (the plant uses 0.9)
  // core::DaeOptions::newtonConvergenceCoefficient. With IDA's 0.33 and a Newton matrix kept over
  // many steps, J v = 0 held only to 4.6e-8 on the trocar (rrrur3.md V24: 1e-8); 0.01 gives 2e-9 for
  // 2.3 instead of 2.1 Newton iterations per communication step.
  double newtonConvergenceCoefficient = 0.01;
};

// Integrates the DAE. step() continues IDA across a change of τ (or restarts it from the current
// (q, v) with consistent values, restartOnInputChange, rrrur3.md §8.4) and restarts it after restore(); a
// restored state therefore continues bit-identically as long as the run it is compared with also
// restarted there (requestRestart()).
class Plant {
 public:
  Plant(const Model& model, PlantOptions options = {}, const PlatformShares& shares = kEqualShares);
  ~Plant();

  // (q, v) must be an IK solution. Throws ModelError if the consistent residual exceeds 1e-10 (at
  // a later restart from an integrated or restored state: 1e-7, its drift).
  void initialize(double t0, const JointVector& q, const JointVector& v, const Vector6d& fe);
  // Advances from time() to time() + h with τ held; throws core::DaeError on failure.
  void step(double h, const Vector6d& tau);
  // Continues the integration without restarting IDA (for one long run under a fixed τ).
  void advanceTo(double t, const Vector6d& tau);

  double time() const noexcept { return t_; }
  const JointVector& q() const noexcept { return q_; }
  const JointVector& v() const noexcept { return v_; }
  // ‖F(t, y, y')‖∞ at the last consistent initialisation.
  double initialResidual() const noexcept { return initialResidual_; }
  double constraintResidual() const;
  double energy() const;
  PlatformPose platformPose() const { return system_.platformPose(q_); }
  // Restores (t, q, v) saved from time(), q(), v(); the next step restarts IDA.
  void restore(double t, const JointVector& q, const JointVector& v);
  // The next step restarts IDA from (t, q, v) (call when saving a state to return to).
  void requestRestart() noexcept { running_ = false; }
  const ClosedLoopSystem& system() const noexcept { return system_; }
  ClosedLoopSystem& system() noexcept { return system_; }
  // IDA's counters since initialize (zero before the first step).
  core::DaeStatistics statistics() const { return integrator_ ? integrator_->statistics() : core::DaeStatistics{}; }

 private:
  void restart(const Vector6d& tau);

  const Model& model_;
  PlantOptions options_;
  ClosedLoopSystem system_;
  core::GglDae dae_;
  std::unique_ptr<core::DaeIntegrator> integrator_;
  Vector6d tau_ = Vector6d::Zero();
  double t_ = 0.0, initialResidual_ = 0.0, residualLimit_ = 0.0;
  JointVector q_ = JointVector::Zero(), v_ = JointVector::Zero();
  bool running_ = false;  // integrator_ holds a live IDA run from (t_, q_, v_) under tau_
};

}  // namespace mechsim::rrrur3
