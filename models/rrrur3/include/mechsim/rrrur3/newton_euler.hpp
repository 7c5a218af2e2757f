#pragma once
// The thesis's Newton–Euler formulation (Ch. 3) with the corrections of rrrur3.md §6.2, §6.3: one
// 6-equation block per body in its own frame, 78 unknowns (6 actuator torques in thesis signs and
// 72 reaction components), solved by dense LU. Statics is the same solve with zero rates (rrrur3.md §7.2).
#include <Eigen/Core>
#include <Eigen/LU>
#include <string>
#include <vector>

#include "mechsim/rrrur3/body_loads.hpp"

namespace mechsim::rrrur3 {

inline constexpr int kNewtonEulerSize = 78;
using NewtonEulerVector = Eigen::Matrix<double, kNewtonEulerSize, 1>;

// Unknown layout of rrrur3.md §6.3 (0-based).
namespace ne {
inline int T12(int i) { return i; }
inline int T23(int i) { return 3 + i; }
inline int F01(int i) { return 6 + 5 * i; }   // Fx Fy Fz Mx My (frame 5, about o54)
inline int F12(int i) { return 21 + 5 * i; }  // Fx Fy Fz My Mz (frame 7, about o76)
inline int F23(int i) { return 36 + 5 * i; }  // Fx Fy Fz My Mz (frame 9, about o98)
inline int F34(int i) { return 51 + 4 * i; }  // Fx Fy Fz My    (frame 11, about oU)
inline int F45(int i) { return 63 + 5 * i; }  // Fx Fy Fz Mx My (frame 14, about o1413)
}  // namespace ne

struct NewtonEulerSolution {
  NewtonEulerVector x;  // the unknowns in the order of rrrur3.md §6.3
  Vector6d tau;         // plugin convention: (τ76, τ98) per chain, τ76 = T12, τ98 = −T23 (E22)
  // Thesis-sign accessors (V19) and full 6-vectors of each reaction in its frame (free components 0).
  double T12(int chain) const { return x[ne::T12(chain)]; }
  double T23(int chain) const { return x[ne::T23(chain)]; }
  Vector6d F01(int chain) const;
  Vector6d F12(int chain) const;
  Vector6d F23(int chain) const;
  Vector6d F34(int chain) const;
  Vector6d F45(int chain) const;
  // The 72 reaction components, in x order (x[6..77]), and their names ("chain1.F01x", ...).
  Eigen::VectorXd reactions() const { return x.tail(kNewtonEulerSize - 6); }
  static const std::vector<std::string>& reactionNames();
};

// Owns the 78×78 matrix and its LU, so repeated solves do not allocate. The matrix depends on the
// configuration only (the loads enter the right-hand side), so a solve at the frames of the
// previous one reuses its factorisation: a controller's feedforward and commanded torques at one
// configuration cost one LU, not two. The result is bit-identical to a fresh solve.
class NewtonEulerSolver {
 public:
  // Throws ParallelSingular if the matrix is numerically singular (type-II singularity).
  const NewtonEulerSolution& solve(const Model& model, const MechanismLoads& loads);
  // LU factorisations so far (one per distinct configuration solved in a row).
  long factorizations() const noexcept { return factorizations_; }

 private:
  bool factored(const Model& model, const std::array<ChainFrames, kChains>& frames) const;
  void factor(const Model& model, const std::array<ChainFrames, kChains>& frames);


  Eigen::Matrix<double, kNewtonEulerSize, kNewtonEulerSize> A_;
  NewtonEulerVector b_;
  Eigen::PartialPivLU<Eigen::Matrix<double, kNewtonEulerSize, kNewtonEulerSize>> lu_{kNewtonEulerSize};
  NewtonEulerSolution solution_;
  Eigen::Matrix<double, 18, 18> reduced_;
  Eigen::PartialPivLU<Eigen::Matrix<double, 18, 18>> reducedLu_{18};
  bool factoredValid_ = false;  // lu_ holds the factorisation at these frames and chain geometry
  std::array<ChainFrames, kChains> factoredFrames_{};
  std::array<ChainGeometry, kChains> factoredGeometry_{};
  long factorizations_ = 0;
};

}  // namespace mechsim::rrrur3
