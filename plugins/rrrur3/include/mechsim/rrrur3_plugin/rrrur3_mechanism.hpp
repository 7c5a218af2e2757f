#pragma once
// The Mechanism contract for rrrur3: description, parameter sets (default, thesis), IK with branch
// codes, FK (task angles Z-Y-Z: refused near θ = 0, where only R is defined, rrrur3.md §8.6), the 78×78
// inverse dynamics with all 72 reactions, instantaneous forward dynamics, energy, the GGL DAE and
// sample task points (the thesis path, then unreachable poses that IK must refuse).
//
// Mechanism parameters are the model's names (Parameters::names()) plus the DAE's external load
// "fe.fx" … "fe.mz" (default 0).
#include <memory>
#include <string>
#include <vector>

#include "mechsim/mechanism.hpp"
#include "mechsim/rrrur3/inverse_dynamics.hpp"
#include "mechsim/rrrur3/model.hpp"

namespace mechsim::rrrur3_plugin {

class ClosedLoopDae;  // the DaeModel of dae(), rrrur3_mechanism.cpp

class Rrrur3Mechanism final : public Mechanism {
 public:
  Rrrur3Mechanism();
  ~Rrrur3Mechanism() override;

  const MechanismDescription& description() const noexcept override { return d_; }
  Outcome useParameterSet(const std::string& name) noexcept override;
  Outcome setParameter(const std::string& name, double value) noexcept override;
  Outcome inverseKinematics(const TaskState& task, const Branch& branch, JointState& joints) noexcept override;
  Outcome forwardKinematics(const JointState& joints, TaskState& task) noexcept override;
  Outcome inverseDynamics(const JointState& joints, const Eigen::VectorXd& load, Efforts& efforts) noexcept override;
  Outcome forwardDynamics(const JointState& joints, const Eigen::VectorXd& actuated, const Eigen::VectorXd& load,
                          Eigen::VectorXd& a) noexcept override;
  Outcome energy(const JointState& joints, double& value) noexcept override;
  const DaeModel* dae() noexcept override;
  const VisualDescription& visuals() const noexcept override { return visuals_; }
  Outcome bodyPoses(const JointState& joints, std::vector<BodyPose>& poses) noexcept override;
  std::vector<TaskState> samples() const override;
  int rejectedSamples() const noexcept override { return 2; }

 private:
  void rebuild(const rrrur3::Parameters& p);

  MechanismDescription d_;
  rrrur3::Parameters parameters_;
  std::unique_ptr<rrrur3::Model> model_;
  VisualDescription visuals_;
  rrrur3::Vector6d fe_ = rrrur3::Vector6d::Zero();
  rrrur3::NewtonEulerSolver solver_;
  std::unique_ptr<ClosedLoopDae> dae_;
};

}  // namespace mechsim::rrrur3_plugin
