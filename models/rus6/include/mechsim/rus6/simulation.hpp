#pragma once
// ForwardSimulation: integrates the rus6 forward-dynamics DAE with core::GglDae and
// core::DaeIntegrator (SUNDIALS IDA), from consistent initial values built from IK (rus6.md §7.5), with the
// input work W(t) = ∫ (Σ t^i θ̇5^i + F_t · v_t + M_t · ω_p) dt carried as one extra differential
// component so that E(t) − E(0) = W(t) can be monitored (rus6.md §7.7).
#include <functional>
#include <memory>

#include "mechsim/core/dae_integrator.hpp"
#include "mechsim/rus6/forward_dynamics.hpp"

namespace mechsim::rus6 {

// Actuator torques as a function of time and state (q, v), evaluated inside the residual at IDA's
// own times: a plant holding its input over a step returns a constant, a test may feed the
// inverse-dynamics torques of a trajectory or add feedback.
using TorqueFunction = std::function<Vector6d(double t, core::ConstVectorRef q, core::ConstVectorRef v)>;

struct SimulationOptions {
  double relativeTolerance = 1e-8;   // rus6.md §7.4
  double positionTolerance = 1e-10;  // absolute, on q (and W)
  double velocityTolerance = 1e-8;   // absolute, on v
  // Absolute tolerances of the multipliers (outside the error test, inside IDA's Newton test).
  // λ (N) needs none to speak of; μ (the GGL drift correction, exact value 0) is converged as far
  // as the index-2 rounding (~eps/h²) allows at the small first steps: 1e-9 fails there.
  double forceMultiplierTolerance = 1.0;
  double driftMultiplierTolerance = 1e-6;
  double maxStepSize = 0.0;          // 0: no limit
  // True if the torque function reads q or v (feedback inside the residual): IDA then forms its
  // Jacobian by plain difference quotients. Otherwise the structured Jacobian below is used.
  bool torqueDependsOnState = false;
  // First step after a (re)start. IDA's own estimate from the tight tolerances is ~1e-20 s, where
  // the index-2 Newton iteration cannot converge.
  double initialStepSize = 1e-5;
  double jacobianReuseCjChange = 0.25;  // core::DaeOptions::jacobianReuseCjChange (the plant uses 0.9)
};

struct Monitor {
  double positionResidual = 0;  // max |Φ_i| (m)
  double normResidual = 0;      // |‖q_p‖ − 1|
  double velocityResidual = 0;  // max |Φ_v v| (m/s)
  double multiplierNorm = 0;    // max |μ*|, μ* = GglDae::convergedDriftMultiplier (m/s)
  double energy = 0;            // E = T + V (J)
  double work = 0;              // W(t) (J)
};

class ForwardSimulation {
 public:
  static constexpr int kDaeSize = 2 * ForwardDynamicsSystem::kConstraints + ForwardDynamicsSystem::kPositions +
                                  ForwardDynamicsSystem::kVelocities;
  static constexpr int kWork = kDaeSize;  // index of W in y
  static constexpr int kSize = kDaeSize + 1;

  // Throws InvalidInputError (rus6.md §7.6) for non-physical inertias.
  ForwardSimulation(const Model& model, ToolLoad load, TorqueFunction torque, SimulationOptions options = {});
  ~ForwardSimulation();

  // Starts at t0 from an IK solution (velocity level at least; accelerations are recomputed from
  // the torques): q, v from IK, then v̇, λ from [M −Jᵀ; J 0], μ = 0, W = 0. Throws ModelError if the
  // residual at t0 exceeds 1e-10.
  void start(double t0, const IkSolution& ik);
  // Restarts from a state y (as y()): q and v projected onto the constraints (they drift while
  // integrated), the quaternion to unit norm, v̇ and λ recomputed for the torques at t, μ = 0. The
  // plant calls this for its first step and after saveState/restoreState.
  void restart(double t, const Eigen::VectorXd& y);
  // The held torques step from `before` to `after` at the current time: IDA continues across the
  // jump of v̇, λ and Ẇ (core::DaeIntegrator::continueAcrossJump) instead of restarting.
  void continueAcrossTorqueJump(const Vector6d& before, const Vector6d& after);
  void advanceTo(double t);
  // For torque functions of time (no sample-and-hold): IDA may step past t up to `horizon`.
  void advanceTo(double t, double horizon);

  double time() const noexcept;
  const Eigen::VectorXd& y() const noexcept;
  const Eigen::VectorXd& yp() const noexcept;
  Monitor monitor() const;
  // Max-norm of F(t, y, y') at the current point.
  double residualNorm() const;
  // The platform motion and all 36 joint coordinates at the current point.
  IkSolution state() const;
  const ForwardDynamicsSystem& system() const noexcept { return system_; }
  const core::GglDae& dae() const noexcept { return dae_; }
  core::DaeStatistics statistics() const;

  // F(t, y, y') of the integrated system (the GGL DAE plus the work row).
  void residual(double t, core::ConstVectorRef y, core::ConstVectorRef yp, core::VectorRef r) const;
  // ∂F/∂y + cj ∂F/∂y': λ, μ and W columns exactly (F is linear in them), the leg columns by
  // difference quotients perturbing the same coordinate of all six legs at once (a leg's
  // coordinates reach only that leg's rows), the 13 platform columns one by one: 20 residual
  // evaluations instead of 86.
  static constexpr int kJacobianResidualEvaluations = 1 + 2 * 3 + 13;
  void jacobian(double t, double cj, core::ConstVectorRef y, core::ConstVectorRef yp, Eigen::MatrixXd& J) const;

 private:
  void consistentStart(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double work);

  ForwardDynamicsSystem system_;
  core::GglDae dae_;
  TorqueFunction torque_;
  std::unique_ptr<core::DaeIntegrator> integrator_;
  mutable Eigen::VectorXd r0_, r1_, yPerturbed_, ypPerturbed_;  // Jacobian scratch
  mutable Eigen::MatrixXd phiQ_, Jv_;
};

}  // namespace mechsim::rus6
