#pragma once
// The immutable model built from Parameters: per-chain placement and attachment frames, body
// inertias (rrrur3.md §4.2 defaults) and the gravity vector. Algorithms take a const Model&; scratch
// space lives in their own Data structs.
#include <Eigen/Core>
#include <array>

#include "mechsim/core/rigid_body.hpp"
#include "mechsim/rrrur3/parameters.hpp"

namespace mechsim::rrrur3 {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct ChainGeometry {
  Eigen::Matrix3d R4;   // frame 4 (fixed): Rz(β10) Rx(β32)
  Eigen::Vector3d O4;   // base joint point o54
  double h65, h87, h109, h1312, h1514;
  Eigen::Matrix3d R17in14;  // frame 17 in frame 14: Rz(β1615) Ry(β1716)
  Eigen::Vector3d r;        // o1413 in frame 17 (rrrur3.md §3.4)
  Eigen::Vector3d r57;      // body-1 statics lever to o76 in frame 5: (0, h65, 0) or the printed one
  std::array<core::RigidBodyInertia, kLinks> links;  // bodies 1..4 in frames 5, 7, 9, 12
};

struct Model {
  // Throws InvalidInputError naming the parameter if lengths are not positive, masses negative or
  // an inertia unphysical.
  explicit Model(const Parameters& parameters);

  Parameters parameters;
  std::array<ChainGeometry, kChains> chain;
  core::RigidBodyInertia platform;  // body 5 in frame 17
  Eigen::Vector3d gravity;          // g0 = (0, 0, −g)
};

}  // namespace mechsim::rrrur3
