#pragma once
// Energy and momentum of a KinematicTree, after forwardKinematics(q, v).
#include "mechsim/core/kinematic_tree.hpp"

namespace mechsim::core {

double kineticEnergy(const KinematicTree& model, const TreeData& data);
// −Σ m_k g·p_Gk (zero at the world origin).
double potentialEnergy(const KinematicTree& model, const TreeData& data);
// Whole-body centre of mass (world).
Eigen::Vector3d centerOfMass(const KinematicTree& model, const TreeData& data);
// [L about the whole-body CoM; linear momentum P].
Vector6d centroidalMomentum(const KinematicTree& model, const TreeData& data);

}  // namespace mechsim::core
