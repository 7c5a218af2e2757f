#pragma once
// The reduced formulation of rrrur3.md §6.4, an independent solver for the same torques as the 78×78:
// unknowns are the wrenches w_i of body 4i on the platform (18), equations are the zero passive
// joint moments of each open chain (4 per chain) and the platform's equilibrium (6).
#include <Eigen/Core>
#include <Eigen/LU>
#include <array>

#include "mechsim/rrrur3/body_loads.hpp"

namespace mechsim::rrrur3 {

inline constexpr double kParallelRcond = 1e-12;  // rrrur3.md §5.5: reciprocal condition of the 18×18

using ReducedMatrix = Eigen::Matrix<double, 18, 18>;

struct ReducedSolution {
  Vector6d tau;                          // (τ76, τ98) per chain, plugin convention
  std::array<core::Wrench, kChains> w;   // force and moment about o1413_i, world
  double rcond = 0.0;
  Vector6d F45(const ChainFrames& f, int chain) const;  // w_i in frame 14: equals the 78×78 F45
};

// The 18×18 matrix at a configuration (unknowns: force and moment about P of each w_i).
void reducedMatrix(const std::array<ChainFrames, kChains>& frames, ReducedMatrix& A);

// The factorised 18×18 matrix of one configuration, for several load cases there (a controller's
// feedforward and commanded torques share one LU and one type-II check).
class ReducedStatics {
 public:
  // Throws ParallelSingular if rcond < kParallelRcond, naming the formulation.
  explicit ReducedStatics(const std::array<ChainFrames, kChains>& frames);
  // loads.frames must be the frames given to the constructor.
  ReducedSolution solve(const MechanismLoads& loads) const;

 private:
  std::array<Matrix6d, kChains> J_;  // chain Jacobians (columns: joint twists about P)
  Eigen::PartialPivLU<ReducedMatrix> lu_;
  double rcond_ = 0.0;
};

ReducedSolution solveReduced(const MechanismLoads& loads);  // ReducedStatics(loads.frames).solve(loads)

}  // namespace mechsim::rrrur3
