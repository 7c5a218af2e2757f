#include "mechsim/rus6/singularity_report.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "mechsim/rus6/inverse_dynamics.hpp"

namespace mechsim::rus6 {

double legSingularityMeasure(const IkSolution& ik, int i) {
  // The eigenvalues of JᵀJ (symmetric, so self-adjoint solver, ascending): σ_min = sqrt of the first.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(ik.legs[i].k.J.transpose() * ik.legs[i].k.J, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, eigen.eigenvalues()[0]));
}

std::string singularityReport(const IkSolution& ik) {
  std::array<double, kLegs> measure{};
  for (int i = 0; i < kLegs; ++i) measure[i] = legSingularityMeasure(ik, i);
  const auto nearest = static_cast<int>(std::min_element(measure.begin(), measure.end()) - measure.begin());
  double others = INFINITY;
  for (int i = 0; i < kLegs; ++i)
    if (i != nearest) others = std::min(others, measure[i]);
  std::ostringstream os;
  os.precision(3);
  os << "leg " << nearest + 1 << " is nearest a singular pose: the smallest singular value of its Jacobian dS/dtheta is "
     << measure[nearest] << " m (the other legs at least " << others
     << " m; 0 where the leg cannot move its S centre in some direction); sigma_min(J_x) = "
     << parallelSingularityMeasure(ik) << " (0 at a parallel singularity)";
  return os.str();
}

}  // namespace mechsim::rus6
