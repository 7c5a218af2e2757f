#include "mechsim/rrrur3/body_loads.hpp"

#include "mechsim/core/error.hpp"

namespace mechsim::rrrur3 {

core::Wrench externalLoadWorld(const Model& model, const Eigen::Matrix3d& RP, const Vector6d& fe) {
  if (model.parameters.feWorldFixed) return {fe.head<3>(), fe.tail<3>()};
  return {RP * fe.head<3>(), RP * fe.tail<3>()};
}

BodyLoad linkLoad(const Model& model, int chain, int b, const ChainFrames& f, const ChainMotion& m) {
  const core::RigidBodyInertia& body = model.chain[chain].links[b];
  const int j = kLinkJoint[b];
  const Eigen::Matrix3d& R = f.linkRotation(b);
  BodyLoad load;
  load.cog = f.point[j] + R * body.centerOfMass;  // frames 5, 7, 9, 12 have their origin at o_j
  load.dAlembert = core::inertialWrench(body, R, m.acceleration(f, j, load.cog), m.omega[j], m.alpha[j], model.gravity);
  return load;
}

BodyLoad platformLoad(const Model& model, const ChainFrames& f, const ChainMotion& m, double share) {
  core::RigidBodyInertia body = model.platform;
  body.mass *= share;
  body.inertia *= share;
  BodyLoad load;
  load.cog = f.P + f.R17 * body.centerOfMass;
  load.dAlembert = core::inertialWrench(body, f.R17, m.acceleration(f, kPlatformJoint, load.cog),
                                        m.omega[kPlatformJoint], m.alpha[kPlatformJoint], model.gravity);
  return load;
}

MechanismLoads computeLoads(const Model& model, const JointVector& q, const JointVector& qd, const JointVector& qdd,
                            const Vector6d& fe) {
  if (!q.allFinite()) throw core::InvalidInputError("rrrur3 dynamics: non-finite joint state or external load");
  std::array<ChainFrames, kChains> frames;
  for (int i = 0; i < kChains; ++i) frames[i] = chainFrames(model.chain[i], q.segment<6>(6 * i));
  return computeLoads(model, frames, qd, qdd, fe);
}

MechanismLoads computeLoads(const Model& model, const std::array<ChainFrames, kChains>& frames, const JointVector& qd,
                            const JointVector& qdd, const Vector6d& fe) {
  if (!qd.allFinite() || !qdd.allFinite() || !fe.allFinite())
    throw core::InvalidInputError("rrrur3 dynamics: non-finite joint state or external load");
  MechanismLoads loads;
  loads.frames = frames;
  for (int i = 0; i < kChains; ++i) {
    const ChainFrames& f = loads.frames[i];
    const ChainMotion m = chainMotion(f, qd.segment<6>(6 * i), qdd.segment<6>(6 * i));
    for (int b = 0; b < kLinks; ++b) loads.links[i][b] = linkLoad(model, i, b, f, m);
    if (i == 0) loads.platform = platformLoad(model, f, m, 1.0);
  }
  loads.externalAtP = externalLoadWorld(model, loads.frames[0].R17, fe);
  return loads;
}

Vector6d jointTorques(const ChainFrames& f, const std::array<BodyLoad, kLinks>& links, const core::Wrench& tip) {
  // Accumulate from the tip inwards: force F and moment N about the world origin of everything
  // distal to joint j; its moment about o_j is N − o_j × F.
  Eigen::Vector3d F = tip.force, N = tip.moment + f.P.cross(tip.force);
  Vector6d tau;
  int next = kLinks - 1;
  for (int j = kChainJoints - 1; j >= 0; --j) {
    for (; next >= 0 && kLinkJoint[next] >= j; --next) {  // links moved by joint j
      const core::Wrench& d = links[next].dAlembert;
      F += d.force;
      N += d.moment + links[next].cog.cross(d.force);
    }
    tau[j] = f.axis[j].dot(N - f.point[j].cross(F));
  }
  return tau;
}

}  // namespace mechsim::rrrur3
