#pragma once
// The slider-crank's visual description (interfaces/mechsim/mechanism.hpp): the base with the pivot
// O and the slider rail, the crank, the rod and the slider. The mechanism moves in the x-z plane, so
// every body frame is a rotation about −y (angle from +x towards +z) and a point of that plane.
#include <Eigen/Core>
#include <vector>

#include "mechsim/mechanism.hpp"
#include "parameters.hpp"

namespace slider_crank {

// Bodies "base", "crank" (frame at O, x along O→A), "rod" (at A, x along A→B), "slider" (at B).
mechsim::VisualDescription visuals(const Parameters& p);
// Their world poses at q = (θ, φ, s). Throws InvalidInputError if the rod end misses the slider pin
// by more than 1e-6 m (an IK or integrated state closes to round-off or the plant's ~1e-8 m).
void bodyPoses(const Parameters& p, const Eigen::Vector3d& q, std::vector<mechsim::BodyPose>& poses);

}  // namespace slider_crank
