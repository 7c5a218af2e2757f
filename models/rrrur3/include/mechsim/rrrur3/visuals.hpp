#pragma once
// The visual description of rrrur3 (interfaces/mechsim/mechanism.hpp): the base with the three base
// joints, per chain links 1–3 (frames 5, 7, 9), the U cross (frame 11) and link 4 (frame 12), and
// the platform (frame 17 at P) with the trocar through its centre; sizes from the parameter set
// (link radius link_radius).
#include <vector>

#include "mechsim/mechanism.hpp"
#include "mechsim/rrrur3/chain_kinematics.hpp"
#include "mechsim/rrrur3/inverse_kinematics.hpp"

namespace mechsim::rrrur3 {

// Bodies: "base", then "chain{c}.link1", ".link2", ".link3", ".cross", ".link4" for c = 1..3, then
// "platform".
VisualDescription visuals(const Model& model);
// World poses of those bodies at the 18 joint positions q. The platform is chain 1's frame 17;
// throws InvalidInputError if the link 4 end (o1413) of chain 2 or 3 misses its platform joint by
// more than kClosureTolerance.
void bodyPoses(const Model& model, const JointVector& q, std::vector<BodyPose>& poses);
// IK closes to ~1e-15 m, the plant holds |Φ| below ~1e-8 m; 1e-6 m accepts both and refuses joint
// vectors that are not assembled.
inline constexpr double kClosureTolerance = 1e-6;

}  // namespace mechsim::rrrur3
