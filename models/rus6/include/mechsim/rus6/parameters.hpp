#pragma once
// rus6 parameters as data (rus6.md §4): the primary geometry per leg, mass properties, loads and the
// singularity thresholds, with the two named sets `thesis` (verbatim, thesis §3.12) and `default`
// (physical link and platform inertias, rus6.md §4.6), each overridable one value at a time by name.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace mechsim::rus6 {

inline constexpr int kLegs = 6;

// Leg i of the thesis is index i − 1 in every array.
struct LegGeometry {
  double d3 = 0, d6 = 0, d9 = 0, d14 = 0;       // base radius, crank, rod, platform radius (m)
  double delta2 = 0, delta4 = 0, delta13 = 0;   // rad
  // Dependent moment arms (rus6.md §4.2, §4.5): l_a = d_G2, l_b = d6 − d_G2, l_c = d_G3, l_d = d9 − d_G3,
  // l_e = d14. Kept as data because the thesis lists them; validate() rejects inconsistent values.
  double la = 0, lb = 0, lc = 0, ld = 0, le = 0;
};

// Thresholds of rus6.md §5.8.
struct Thresholds {
  double epsK = 1e-12;   // reach, relative
  double epsD = 1e-8;    // crank dead-centre, |D| / (d6 d9)
  double epsU = 1e-8;    // U-joint gimbal, |cos θ8|
  double epsS = 1e-9;    // S-joint ZXZ degeneracy, sin θ11
  double epsII = 1e-10;  // parallel singularity, σ_min(J_x)
};

struct Parameters {
  std::string setName;
  std::array<LegGeometry, kLegs> legs;
  double dG2 = 0, dG3 = 0;                    // CoM offsets along the crank and rod (m)
  double m2 = 0, m3 = 0, mp = 0, mc = 0;      // crank, rod, platform, body c (kg)
  Eigen::Matrix3d I25 = Eigen::Matrix3d::Zero();  // crank, frame 5, about G2 (kg·m²)
  Eigen::Matrix3d I38 = Eigen::Matrix3d::Zero();  // rod, frame 8, about G3
  Eigen::Matrix3d Ipp = Eigen::Matrix3d::Zero();  // platform, frame p, about R_p
  Eigen::Matrix3d Icp = Eigen::Matrix3d::Zero();  // body c, frame p, about its own CoM (M4)
  Eigen::Vector3d lt = Eigen::Vector3d::Zero();   // tool-force point, frame p (m)
  Eigen::Vector3d lf = Eigen::Vector3d::Zero();   // CoM of body c, frame p (m)
  double g = 0;                                // gravity along world −z (m/s²)
  double ft = 0, mt = 0;                       // tool force (N) and moment (N·m) along world −z
  Thresholds eps;
};

// The named sets (rus6.md §4.6); throws InvalidInputError naming the known sets for any other name.
Parameters parameterSet(const std::string& name);
const std::vector<std::string>& parameterSetNames();

// Overrides one value by name (SI units, angles in rad): "g", "f_t", "m_t", "m2", "m3", "m_p",
// "m_c", "d_G2", "d_G3" (both update the dependent arms), "d3" | "d6" | "d9" | "d14" | "delta2" |
// "delta4" | "delta13" for every leg or "leg{i}.<name>" for one (d6, d9, d14 update the dependent
// arms), "l_a" … "l_e" (or "leg{i}.l_a" …, checked by validate), "I25.xx" … "I_cp.yz" (off-diagonal
// entries are set symmetrically), "l_t.x" … "l_f.z", "eps_K", "eps_D", "eps_U", "eps_S", "eps_II".
// Throws InvalidInputError for an unknown name or a non-finite value.
void setParameter(Parameters& p, const std::string& name, double value);
// Every name setParameter accepts, for documentation and plugin variable tables.
std::vector<std::string> parameterNames();
// The SI unit of a name setParameter accepts ("m", "rad", "kg", "kg.m2", "N", "N.m", "m/s2", "1" for
// the thresholds); throws InvalidInputError naming it if unknown.
std::string parameterUnit(const std::string& name);
double getParameter(const Parameters& p, const std::string& name);

// rus6.md §4.5: dependent values within 1e-12 m, positive lengths and masses, symmetric inertias, g ≥ 0.
// Throws InvalidInputError naming the parameter (and leg) and the reason.
void validate(const Parameters& p);

// rus6.md §7.6: forward dynamics needs physical inertias. Throws InvalidInputError with the refusal message.
void requirePhysicalInertias(const Parameters& p);

}  // namespace mechsim::rus6
