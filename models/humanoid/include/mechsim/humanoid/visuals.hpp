#pragma once
// The visual description of the humanoid (interfaces/mechsim/mechanism.hpp): one visual body per
// tree body (humanoid.md §4, bodyNames() order), each drawn as the bones from its origin to its
// children's joints, with boxes for the pelvis, the soles (the sole rectangle of the parameters,
// marked Shape::sole) and a head on the upper torso; sizes from the parameter set.
#include <vector>

#include "mechsim/core/kinematic_tree.hpp"
#include "mechsim/humanoid/humanoid_model.hpp"
#include "mechsim/mechanism.hpp"

namespace mechsim::humanoid {

VisualDescription visuals(const HumanoidModel& model);
// World poses of the tree bodies at q (29: pelvis quaternion, position, 22 joints), from the tree's
// forward kinematics into `data`.
void bodyPoses(const HumanoidModel& model, core::TreeData& data, const Eigen::VectorXd& q, std::vector<BodyPose>& poses);

}  // namespace mechsim::humanoid
