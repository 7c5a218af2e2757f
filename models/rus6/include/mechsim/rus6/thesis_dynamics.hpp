#pragma once
// The thesis's inverse dynamics (thesis Ch. 3; rus6.md §6.1–6.2): per-body Newton–Euler equations of crank,
// rod and platform in their local frames, assembled into one 78×78 linear system whose unknowns are the
// six torques and every joint reaction. The cross-check for the production path; it also offers
// the thesis's U-joint moment axis (erratum U1).
#include <Eigen/Core>

#include "mechsim/rus6/body_dynamics.hpp"
#include "mechsim/rus6/inverse_kinematics.hpp"
#include "mechsim/rus6/reactions.hpp"

namespace mechsim::rus6 {

class ThesisDynamics {
 public:
  static constexpr int kSize = 78;
  static constexpr int kLegColumns = 13;  // f5[3], m5_2, m5_3, t, f8[3], m8, f9[3]
  static constexpr int kLegRows = 12;     // (3.3), (3.4), (3.5), (3.6)

  explicit ThesisDynamics(UMomentAxis axis = UMomentAxis::correct);

  // `ik` solved to the acceleration level. Throws core::SingularityError (parallel singularity)
  // when the reciprocal condition estimate of the system is below ε_II.
  void solve(const Model& model, const IkSolution& ik, const ToolLoad& load, DynamicsResult& result);

  // The last system and its solution, in the thesis's local unknowns.
  const Eigen::MatrixXd& matrix() const noexcept { return A_; }
  const Eigen::VectorXd& unknowns() const noexcept { return x_; }

 private:
  void assemble(const Model& model, const IkSolution& ik, const ToolLoad& load);

  UMomentAxis axis_;
  Eigen::MatrixXd A_;
  Eigen::VectorXd rhs_, x_;
};

}  // namespace mechsim::rus6
