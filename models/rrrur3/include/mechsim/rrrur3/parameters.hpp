#pragma once
// Parameters of the 3-RRRUR mechanism as plain data, in SI units (rrrur3.md §4). Defaults are Table
// 2.6.1 of the thesis converted from mm/deg; every value can be overridden by name:
//   "h65"          all three chains          "chain2.h65"   chain 2 only (chains are 1..3)
//   "m5", "yG5"    platform                   "g"            gravity magnitude (along −k0)
//   "thesis_z57", "platform_cog_at_centre", "fe_world_fixed"  options (0 or 1, rrrur3.md §4.2)
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace mechsim::rrrur3 {

inline constexpr int kChains = 3;
inline constexpr int kChainJoints = 6;  // θ54, θ76, θ98, θ1110, θ1211, θ1413
inline constexpr int kLinks = 4;        // bodies 1i..4i

struct ChainParameters {
  double beta10 = 0.0, h21 = 0.0, beta32 = 0.0, h43 = 0.0;             // base placement
  double h65 = 0.0, h87 = 0.0, h109 = 0.0, h1312 = 0.0, h1514 = 0.0;   // link lengths
  double beta1615 = 0.0, beta1716 = 0.0;                               // platform attachment
  std::array<double, kLinks> mass{};                                    // m1..m4
  std::array<Eigen::Vector3d, kLinks> cog{};  // G1 in frame 5, G2 in 7, G3 in 9, G4 in 12 (E25)
  Eigen::Vector3d r57 = Eigen::Vector3d::Zero();  // printed frame-7 origin in frame 5 (E17 option)
  double linkRadius = 0.0;                        // default cylinder inertias (rrrur3.md §4.2)
};

struct Parameters {
  std::array<ChainParameters, kChains> chain;
  double platformMass = 0.0;
  Eigen::Vector3d platformCog = Eigen::Vector3d::Zero();  // G5 in frame 17
  double gravity = 0.0;                                   // along −k0
  bool thesisZ57 = false;            // E17: statics lever (0, 50, 10) mm for body 1
  bool platformCogAtCentre = false;  // E24: G5 at the platform centre
  bool feWorldFixed = false;         // E30: F_e given in frame 0 instead of frame 17

  // Table 2.6.1 in SI with the [D] defaults of rrrur3.md §4.2.
  static Parameters thesis();
  // Named sets: "default" = thesis() (the decisions of rrrur3.md §4.2); "thesis" = the thesis's own equations
  // where they differ: the printed z57 lever (E17) and G5 at the platform centre (E24, eq. 3.2.5).
  static const std::vector<std::string>& setNames();
  static Parameters named(const std::string& set);
  // Sets one parameter by name (see above); throws InvalidInputError naming it if unknown/non-finite.
  void set(const std::string& name, double value);
  double get(const std::string& name) const;
  // Every settable name, chain-specific ones included.
  static std::vector<std::string> names();
  // The SI unit of a settable name ("m", "rad", "kg", "m/s2"; "1" for the on/off options), for
  // variable tables; throws InvalidInputError naming it if unknown.
  static std::string unit(const std::string& name);
};

// The thesis's external platform load F_e = [f; m] (§3.2.6): [0, 0, 2 N, 0, 0, 0.5 N·m].
Eigen::Matrix<double, 6, 1> thesisExternalLoad();

}  // namespace mechsim::rrrur3
