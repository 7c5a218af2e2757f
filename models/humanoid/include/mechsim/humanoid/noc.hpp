#pragma once
// Natural orthogonal complement dynamics exactly as the thesis sets it up (humanoid.md §10.2, thesis
// §3.2, §4.1.4 with errata E11–E14): stacked CoM twists t = T ν (T is 138 × 28, built from the
// column rule), Ṫ with the correct axis derivatives (or the thesis's [0; a × ṙ], E13, for V18),
// M = blockdiag(I_Gk, m_k 1), W = blockdiag(Ω_k, 0), and
//   b = I ν̇ + C ν − γ − Tᵀ w^E,  I = TᵀMT,  C = Tᵀ(MṪ + WMT),  γ = Tᵀ w^G,
// so that b[6:28] are the joint torques and b[0:6] the base residual. C ν is evaluated without
// forming C.
#include "mechsim/humanoid/humanoid_model.hpp"

namespace mechsim::humanoid {

class NocDynamics {
 public:
  explicit NocDynamics(const HumanoidModel& model);

  // Forms T and Ṫ at (q, ν); thesisTdot drops the axis derivatives as the thesis prints (E13).
  void update(const Eigen::VectorXd& q, const Eigen::VectorXd& v, bool thesisTdot = false);
  const Eigen::MatrixXd& T() const noexcept { return T_; }
  const Eigen::MatrixXd& Tdot() const noexcept { return Tdot_; }
  // Generalized inertia I = TᵀMT (28 × 28), after update.
  Eigen::MatrixXd generalizedInertia() const;
  // b for the accelerations ν̇ and the stacked external wrenches w^E (138: [moment about G_k;
  // force] per body, world), after update.
  Eigen::VectorXd b(const Eigen::VectorXd& vdot, const Eigen::VectorXd& wE) const;
  // Tree data of the last update (poses, CoMs, spatial velocities).
  const core::TreeData& data() const noexcept { return data_; }

 private:
  const HumanoidModel& model_;
  core::TreeData data_;
  Eigen::MatrixXd T_, Tdot_;
  Eigen::VectorXd v_;
};

}  // namespace mechsim::humanoid
