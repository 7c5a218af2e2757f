#include "mechsim/rrrur3/model.hpp"

#include <cmath>
#include <string>

#include "mechsim/core/error.hpp"
#include "mechsim/core/rotations.hpp"

namespace mechsim::rrrur3 {

namespace {

void requirePositive(double value, const std::string& name) {
  if (!(value > 0.0)) throw core::InvalidInputError("rrrur3 parameter '" + name + "' must be > 0");
}

// Solid cylinder of radius r and length L along the body y-axis (rrrur3.md §4.2).
core::RigidBodyInertia cylinder(double mass, double radius, double length, const Eigen::Vector3d& cog) {
  core::RigidBodyInertia b;
  b.mass = mass;
  b.centerOfMass = cog;
  const double transverse = mass * (3.0 * radius * radius + length * length) / 12.0;
  b.inertia = Eigen::Vector3d(transverse, mass * radius * radius / 2.0, transverse).asDiagonal();
  return b;
}

}  // namespace

Model::Model(const Parameters& p) : parameters(p) {
  using core::Rx;
  using core::Ry;
  using core::Rz;
  for (int i = 0; i < kChains; ++i) {
    const ChainParameters& c = p.chain[i];
    const std::string prefix = "chain" + std::to_string(i + 1) + ".";
    for (auto [value, name] : {std::pair{c.h65, "h65"}, {c.h87, "h87"}, {c.h109, "h109"}, {c.h1312, "h1312"},
                               {c.h1514, "h1514"}, {c.linkRadius, "link_radius"}})
      requirePositive(value, prefix + name);
    ChainGeometry& g = chain[i];
    g.R4 = Rz(c.beta10) * Rx(c.beta32);
    g.O4 = Rz(c.beta10) * Eigen::Vector3d(0.0, c.h21, 0.0) + g.R4 * Eigen::Vector3d(0.0, c.h43, 0.0);
    g.h65 = c.h65;
    g.h87 = c.h87;
    g.h109 = c.h109;
    g.h1312 = c.h1312;
    g.h1514 = c.h1514;
    g.R17in14 = Rz(c.beta1615) * Ry(c.beta1716);
    g.r = g.R17in14.transpose() * Eigen::Vector3d(0.0, -c.h1514, 0.0);
    g.r57 = p.thesisZ57 ? c.r57 : Eigen::Vector3d(0.0, c.h65, 0.0);
    const double lengths[kLinks] = {c.h65, c.h87, c.h109, c.h1312};
    for (int b = 0; b < kLinks; ++b) {
      const std::string name = prefix + "m" + std::to_string(b + 1);
      if (!(c.mass[b] >= 0.0)) throw core::InvalidInputError("rrrur3 parameter '" + name + "' must be >= 0");
      g.links[b] = cylinder(c.mass[b], c.linkRadius, lengths[b], c.cog[b]);
      if (c.mass[b] > 0.0) core::requirePhysicalInertia(g.links[b].inertia, prefix + "body" + std::to_string(b + 1) + " inertia");
    }
  }
  if (!(p.platformMass >= 0.0)) throw core::InvalidInputError("rrrur3 parameter 'm5' must be >= 0");
  // Thin equilateral plate of side a = √3·h1514 in the x17–y17 plane, about G5 (rrrur3.md §4.2).
  const double a = std::sqrt(3.0) * p.chain[0].h1514, m5 = p.platformMass;
  platform.mass = m5;
  platform.centerOfMass = p.platformCogAtCentre ? Eigen::Vector3d::Zero() : p.platformCog;
  platform.inertia = Eigen::Vector3d(m5 * a * a / 24.0, m5 * a * a / 24.0, m5 * a * a / 12.0).asDiagonal();
  if (m5 > 0.0) core::requirePhysicalInertia(platform.inertia, "platform (body 5) inertia");
  gravity = Eigen::Vector3d(0.0, 0.0, -p.gravity);
}

}  // namespace mechsim::rrrur3
