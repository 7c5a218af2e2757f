#pragma once
// Shared fixtures of the rus6 test suites: models, the thesis trajectory solved by IK, sampling.
#include <cmath>
#include <vector>

#include "mechsim/rus6/inverse_kinematics.hpp"
#include "mechsim/rus6/joint_space.hpp"
#include "mechsim/rus6/thesis_trajectory.hpp"

namespace mechsim::rus6::test {

inline Model makeModel(const char* set = "default") { return Model(parameterSet(set)); }

inline IkSolution solveTrajectory(const Model& model, double t, AssemblyMode mode,
                                  IkLevel level = IkLevel::acceleration, double duration = 10.0) {
  IkSolution ik;
  inverseKinematics(model, platformMotion(thesisTrajectory(duration).at(t)), assemblyBranch(mode), level, ik);
  return ik;
}

// Samples every `step` seconds over [0, duration], both ends included (rus6.md §10: at least every 0.1 s).
inline std::vector<double> sampleTimes(double step = 0.1, double duration = 10.0) {
  std::vector<double> t;
  const int n = static_cast<int>(std::lround(duration / step));
  for (int k = 0; k <= n; ++k) t.push_back(k * step);
  return t;
}

inline const AssemblyMode kModes[] = {AssemblyMode::A, AssemblyMode::B};
inline const char* modeName(AssemblyMode m) { return m == AssemblyMode::A ? "A" : "B"; }

// Angle differences modulo 2π.
inline Eigen::VectorXd wrapped(Eigen::VectorXd d) {
  for (Eigen::Index k = 0; k < d.size(); ++k) d[k] = std::remainder(d[k], 2.0 * M_PI);
  return d;
}

}  // namespace mechsim::rus6::test

#include "mechsim/rus6/inverse_dynamics.hpp"
#include "mechsim/rus6/simulation.hpp"

namespace mechsim::rus6::test {

// Inverse-dynamics torques of the thesis trajectory at time t (tool loads of the model).
inline Vector6d trajectoryTorques(const Model& model, double t, AssemblyMode mode) {
  DynamicsResult r;
  inverseDynamics(model, solveTrajectory(model, t, mode), toolLoadOf(model.parameters()), r);
  return r.tau;
}

inline IkSolution solveHome(const Model& model, AssemblyMode mode, const Eigen::Vector3d& v = Eigen::Vector3d::Zero(),
                            const Eigen::Vector3d& omega = Eigen::Vector3d::Zero()) {
  PlatformMotion m;
  m.r = {0, 0, 0.3};
  m.v = v;
  m.omega = omega;
  IkSolution ik;
  inverseKinematics(model, m, assemblyBranch(mode), IkLevel::acceleration, ik);
  return ik;
}

inline TorqueFunction constantTorques(const Vector6d& tau) {
  return [tau](double, core::ConstVectorRef, core::ConstVectorRef) { return tau; };
}

// Position (m) and orientation (rad, angle of Qd Qᵀ) errors between two platform poses.
struct PoseError {
  double position, orientation;
};
inline PoseError poseError(const PlatformMotion& actual, const PlatformMotion& desired) {
  return {(actual.r - desired.r).norm(), Eigen::AngleAxisd(desired.Q * actual.Q.transpose()).angle()};
}

}  // namespace mechsim::rus6::test
