#pragma once
// Forward dynamics of the rus6 robot as a core::ConstrainedSystem (rus6.md §7): the cut-open tree
// (six legs in joint coordinates) plus the free platform, closed by the 18 S-joint constraints,
// for core::GglDae (stabilized index-2 form) and core::DaeIntegrator.
//
//   q (25) = θ_leg,i = (θ5, θ7, θ8), i = 1..6; r = R_p; q_p = [w, x, y, z]
//   v (24) = θ̇_leg,i; V_p (world); ω_b = Qpᵀ ω_p (body)
//   λ (18) = S-joint forces F9^i (rod → platform, world); μ (18) the GGL multipliers
//
// Quaternion: every function uses the normalized q̂ = q_p/‖q_p‖, so the dynamics does not depend on
// the norm. The norm is an invariant of the exact equations (q_pᵀ G(q_p) = 0, Φ_q q_p = 0), but BDF
// does not conserve quadratic invariants, so q̇_p = ½ q_p*(0, ω_b) + κ (1 − ‖q_p‖²) q_p with
// κ = kNormStabilization pulls it back (the term vanishes on the exact solution and is invisible to
// Φ); ForwardSimulation also projects q_p to unit norm at every (re)start.
#include "mechsim/core/ggl_dae.hpp"
#include "mechsim/rus6/body_dynamics.hpp"
#include "mechsim/rus6/energy.hpp"
#include "mechsim/rus6/inverse_kinematics.hpp"

namespace mechsim::rus6 {

class ForwardDynamicsSystem : public core::ConstrainedSystem {
 public:
  static constexpr int kPositions = 25, kVelocities = 24, kConstraints = 18, kInputs = 6;
  static constexpr int kPlatform = 18;  // offset of r (in q) and V_p (in v)
  static constexpr int kQuaternion = 21;
  static constexpr double kNormStabilization = 100.0;  // 1/s

  // Throws InvalidInputError with the rus6.md §7.6 refusal unless every inertia is physical.
  ForwardDynamicsSystem(const Model& model, ToolLoad load);

  int positionSize() const override { return kPositions; }
  int velocitySize() const override { return kVelocities; }
  int constraintSize() const override { return kConstraints; }
  int inputSize() const override { return kInputs; }
  void positionRate(core::ConstVectorRef q, core::ConstVectorRef v, core::VectorRef qdot) const override;
  void constraints(core::ConstVectorRef q, core::VectorRef phi) const override;
  void constraintJacobians(core::ConstVectorRef q, Eigen::MatrixXd& phiQ, Eigen::MatrixXd& J) const override;
  void motionResidual(double t, core::ConstVectorRef q, core::ConstVectorRef v, core::ConstVectorRef vdot,
                      core::ConstVectorRef u, core::VectorRef r) const override;
  // M by 7 residual passes instead of ConstrainedSystem's 25: a leg's rows depend on its own three
  // accelerations only and the platform's on its six, so one pass sets a column of every block.
  void massMatrix(core::ConstVectorRef q, Eigen::MatrixXd& M) const override;
  // B u: crank torque u_i acts on the crank angle θ_i, v index 3i.
  void inputForces(double t, core::ConstVectorRef q, core::ConstVectorRef v, core::ConstVectorRef u,
                   core::VectorRef Bu) const override;
  // Analytic: γ_i = Qp (ω_b × (ω_b × s_i)) − c_i (rus6.md §7.5).
  void jacobianRateTimesVelocity(core::ConstVectorRef q, core::ConstVectorRef v, core::VectorRef jdotV) const override;
  double energy(core::ConstVectorRef q, core::ConstVectorRef v) const override;

  const Model& model() const noexcept { return model_; }
  const ToolLoad& load() const noexcept { return load_; }

  // Packing between IK solutions and (q, v, v̇): q_p signed so that q0 ≥ 0.
  static void pack(const IkSolution& ik, Eigen::VectorXd& q, Eigen::VectorXd& v, Eigen::VectorXd& vdot);
  // Platform motion of (q, v, v̇) in world components.
  static PlatformMotion platformMotion(core::ConstVectorRef q, core::ConstVectorRef v, core::ConstVectorRef vdot);
  // Legs of (q, v, v̇) with S-joint angles, rates and accelerations (for reporting all 36 joints).
  void unpack(core::ConstVectorRef q, core::ConstVectorRef v, core::ConstVectorRef vdot, IkSolution& out) const;
  // Input power Σ t^i θ̇5^i + F_t · v_t + M_t · ω_p.
  double inputPower(core::ConstVectorRef q, core::ConstVectorRef v, core::ConstVectorRef u) const;

 private:
  const Model& model_;
  ToolLoad load_;
};

}  // namespace mechsim::rus6
