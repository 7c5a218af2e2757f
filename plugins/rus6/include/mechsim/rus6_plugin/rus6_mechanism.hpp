#pragma once
// The Mechanism contract for rus6 (direct library use, no value references). Joint vectors are the
// 36 coordinates θ5, θ7, θ8, θ10, θ11, θ12 per leg; task vectors (x, y, z, ψ, θ, φ) with Z-Y-Z
// angles; external loads (f_t, m_t). The DAE is the GGL form of rus6.md §7 (y: 85 components).
#include <memory>
#include <string>
#include <vector>

#include "mechsim/mechanism.hpp"
#include "mechsim/rus6/inverse_kinematics.hpp"

namespace mechsim::rus6_plugin {

class Rus6Dae;  // the DaeModel of dae(), rus6_mechanism.cpp

class Rus6Mechanism final : public Mechanism {
 public:
  Rus6Mechanism();
  ~Rus6Mechanism() override;

  const MechanismDescription& description() const noexcept override { return description_; }
  Outcome useParameterSet(const std::string& name) noexcept override;
  Outcome setParameter(const std::string& name, double value) noexcept override;
  Outcome inverseKinematics(const TaskState& task, const Branch& branch, JointState& joints) noexcept override;
  Outcome forwardKinematics(const JointState& joints, TaskState& task) noexcept override;
  Outcome inverseDynamics(const JointState& joints, const Eigen::VectorXd& externalLoad, Efforts& efforts) noexcept override;
  Outcome forwardDynamics(const JointState& joints, const Eigen::VectorXd& actuated, const Eigen::VectorXd& externalLoad,
                          Eigen::VectorXd& a) noexcept override;
  Outcome energy(const JointState& joints, double& value) noexcept override;
  const DaeModel* dae() noexcept override;
  const VisualDescription& visuals() const noexcept override { return visuals_; }
  Outcome bodyPoses(const JointState& joints, std::vector<BodyPose>& poses) noexcept override;
  std::vector<TaskState> samples() const override;
  int rejectedSamples() const noexcept override { return 1; }

 private:
  void rebuild();
  rus6::Branch branchOf(const Branch& branch) const;

  // IK at the platform motion the joints imply, with the joints' own branch; refuses a joint state
  // that is not assembled (θ5, θ7, θ8 of a leg off the IK solution by more than 1e-6 rad).
  void solveJoints(const JointState& joints, rus6::IkLevel level);

  MechanismDescription description_;
  rus6::Parameters parameters_;
  std::unique_ptr<rus6::Model> model_;
  std::unique_ptr<Rus6Dae> dae_;
  VisualDescription visuals_;
  rus6::IkSolution ik_;
};

}  // namespace mechsim::rus6_plugin
