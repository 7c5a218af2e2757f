#pragma once
// Humanoid parameters as data (humanoid.md §4.2, §4.4, §6): every length, mass, CoM and inertia has a stable
// key and can be overridden one by one or from a YAML parameter file. Lengths in m, masses in kg,
// inertias in kg·m² about the body CoM in body axes.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace mechsim::humanoid {

inline constexpr int kBodyCount = 23;
// Body names in tree order (humanoid.md §4): pelvis 0 … right.forearm 22.
const std::array<std::string, kBodyCount>& bodyNames();

struct BodyParameters {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // body frame; default = the thesis midpoint rule
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  bool comGiven = false;  // true: com was set explicitly and no longer follows the geometry
};

enum class IdMode { physical, thesis };
enum class FootPoint { ankle, toeCg };

struct HumanoidParameters {
  // Leg geometry, Table 4.1.1(b) [T].
  double y21 = 0.1607, y43 = 0.0500, z65 = 0.4660, z87 = 0.3380, z1110 = 0.0550, z1312 = 0.0300,
         x1413 = 0.1500, xgp = 0.053, z10 = 0.0;
  // Upper-body geometry, humanoid.md §4.4 [A].
  double up_z10 = 0.1368, up_z32 = 0.2024, up_z54 = 0.1603, up_x65 = 0.1607, up_x87 = 0.0500,
         up_z109 = 0.2645, up_y1211 = 0.2525;
  std::array<BodyParameters, kBodyCount> bodies;
  double gravity = 9.81;
  bool leftToeLocked = true, rightToeLocked = true;
  double leftToeLockValue = 0.0, rightToeLockValue = 0.0;
  double ikSingularTol = 1e-6;
  FootPoint ikFootPoint = FootPoint::ankle;
  double zyzSingularTol = 1e-6;
  IdMode idMode = IdMode::physical;
  bool thesisTdot = false;  // id.tdot = thesis (V18 only)
  double thesisForce = 1.0;
  Eigen::Vector3d thesisForceOffset{0.053, 0.0, 0.0};
  double dsLength = 0.1;
  // Sole rectangle about the sole point S in the foot frame [A, documented default: the thesis gives
  // none, humanoid.md §6.4]: heel 0.05 m behind the ankle, toe tip at x_1413 + 2 x_gp = 0.256 m, width 0.09 m
  // (the foot and toe box width of humanoid.md §6.3).
  double soleHeel = 0.05, soleToe = 0.256, soleHalfWidth = 0.045;
  double friction = 0.8;  // contact.friction [A]: rubber sole on a hard floor
  // contact.min_normal_force [A]: a normal force at or below this is no support (1 µN: far below any
  // load of a walking robot, far above the round-off of the weld force, ~1e-12 N). Without support
  // the ZMP is undefined (ContactWrench::copDefined).
  double minNormalForce = 1e-6;

  // The thesis set differs from the default only in id.mode (humanoid.md §6.5).
  static HumanoidParameters defaults();
  static HumanoidParameters thesisSet();

  // Sets one key (humanoid.md §6.6 names). Vector keys: body.<name>.com (3), body.<name>.inertia (6:
  // xx, yy, zz, xy, xz, yz), thesis.force_offset (3); a left.* body key is mirrored to right.*
  // (y of com, xy and yz of the inertia negated) unless mirror = false. Throws InvalidInputError
  // naming the key and the reason (unknown key, wrong size, invalid mass or inertia).
  void set(const std::string& key, const std::vector<double>& value, bool mirror = true);
  void set(const std::string& key, double value) { set(key, std::vector<double>{value}); }
  // Applies a YAML file of `key: value` or `key: [v1, v2, ...]` lines: mass.total first, then the
  // other keys; right.* keys in the file win over mirrored left.* ones. Errors name file:line.
  void loadFile(const std::string& path);
  // Every key with its value, one `key: value` line each, so a run can be reproduced.
  std::string echo() const;
};

}  // namespace mechsim::humanoid
