#pragma once
// The visual description of rus6 (interfaces/mechsim/mechanism.hpp): the base with the six motors,
// per leg the crank (frame 5 at A) and the rod (frame 8 at B) with its U and S joints, and the
// platform (frame p at R_p); sizes from the parameter set.
#include <vector>

#include "mechsim/mechanism.hpp"
#include "mechsim/rus6/model.hpp"

namespace mechsim::rus6 {

// Bodies: "base", then "leg{i}.crank", "leg{i}.rod" for i = 1..6, then "platform".
VisualDescription visuals(const Model& model);
// World poses of those bodies at the 36 joint positions q (jointVector order). The platform is
// reached through the leg platformFromJoints uses; throws InvalidInputError if another leg's rod
// end misses its platform joint by more than kClosureTolerance.
void bodyPoses(const Model& model, const Eigen::VectorXd& q, std::vector<BodyPose>& poses);
// A joint state from IK closes to ~1e-15 m, one the plant integrates to its constraint tolerance
// (~1e-8 m); 1e-6 m accepts both and refuses joint vectors that are not assembled.
inline constexpr double kClosureTolerance = 1e-6;

}  // namespace mechsim::rus6
