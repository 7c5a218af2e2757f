#pragma once
// Helpers the mechanism checks share: sample bookkeeping, IK along a short path through a sample,
// finite differences of IK positions, the joint state the dynamics checks start from.
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "mechsim/mechanism.hpp"

namespace mechsim::conformance {

// "sample 2 (slider.x = 0.25, …)".
std::string describeSample(const MechanismDescription& d, const std::vector<TaskState>& samples, int index);
// "" if the outcome succeeded, else "<call> failed: <message>".
std::string outcomeError(const std::string& call, const Outcome& o);
// Number of samples IK must accept (the first samples().size() − rejectedSamples()).
int acceptedCount(const Mechanism& m);

// max |a − b| / max(1, max |b|): relative, and meaningful where b is near zero.
double relativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

// Pairs (position index, velocity index) of coordinates whose rate is the velocity: all of them when
// nq = nv, else those with the same name in both lists (a quaternion's rate is not a velocity).
std::vector<std::pair<int, int>> rateCoordinates(const MechanismDescription& d);

// Finite-difference estimates of q̇ and q̈ along x(t) = x + t ẋ + ½ t² ẍ at t = 0, from IK positions
// at t = ±h, ±h/2, 0 with Richardson extrapolation (truncation O(h⁴)); h = pathStep(sample).
struct PathDerivatives {
  Eigen::VectorXd qdot, qddot;
  double h = 0.0;
};
std::string pathDerivatives(Mechanism& m, const TaskState& sample, PathDerivatives& out);

// The joint state the dynamics checks start from: IK positions, and velocities from finite
// differences of IK positions where nq = nv (so a wrong IK velocity is reported by ik.velocity
// alone), IK velocities otherwise; accelerations from IK.
std::string dynamicsState(Mechanism& m, const TaskState& sample, JointState& joints);

// u for dae(): (efforts, loads) or efforts alone, as the DAE's inputSize() says; "" or why not.
std::string daeInputs(const DaeModel& dae, const Eigen::VectorXd& efforts, const Eigen::VectorXd& loads,
                      Eigen::VectorXd& u);

}  // namespace mechsim::conformance
