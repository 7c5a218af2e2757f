#include "mechsim/rrrur3/parameters.hpp"

#include <cmath>

#include "mechsim/core/error.hpp"

namespace mechsim::rrrur3 {

namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = M_PI / 180.0;

// The per-chain symbols, in Table 2.6.1 order; each resolves to a double inside ChainParameters.
const std::vector<std::string>& chainSymbols() {
  static const std::vector<std::string> symbols = {
      "beta10", "h21",   "beta32", "h43",   "h65",   "h87",   "h109",  "h1312", "h1514", "beta1615",
      "beta1716", "m1",  "m2",     "m3",    "m4",    "x57",   "y57",   "z57",   "xG1",   "yG1",
      "zG1",    "xG2",   "yG2",    "zG2",   "xG3",   "yG3",   "zG3",   "xG4",   "yG4",   "zG4",
      "link_radius"};
  return symbols;
}

template <class C>  // ChainParameters, const or not
auto chainField(C& c, const std::string& s) -> decltype(&c.h21) {
  if (s == "beta10") return &c.beta10;
  if (s == "h21") return &c.h21;
  if (s == "beta32") return &c.beta32;
  if (s == "h43") return &c.h43;
  if (s == "h65") return &c.h65;
  if (s == "h87") return &c.h87;
  if (s == "h109") return &c.h109;
  if (s == "h1312") return &c.h1312;
  if (s == "h1514") return &c.h1514;
  if (s == "beta1615") return &c.beta1615;
  if (s == "beta1716") return &c.beta1716;
  if (s == "link_radius") return &c.linkRadius;
  if (s.size() == 2 && s[0] == 'm' && s[1] >= '1' && s[1] <= '4') return &c.mass[s[1] - '1'];
  if (s.size() == 3 && s.substr(1) == "57" && s[0] >= 'x' && s[0] <= 'z') return &c.r57[s[0] - 'x'];
  if (s.size() == 3 && s[1] == 'G' && s[0] >= 'x' && s[0] <= 'z' && s[2] >= '1' && s[2] <= '4')
    return &c.cog[s[2] - '1'][s[0] - 'x'];
  return nullptr;
}

// Resolves a name to its storage in p (nullptr if unknown); chain-wide names resolve to chain 1
// and set() copies them to all chains.
template <class P>
auto field(P& p, const std::string& name, int& chain) -> decltype(&p.gravity) {
  chain = -1;
  if (name == "m5") return &p.platformMass;
  if (name == "xG5") return &p.platformCog[0];
  if (name == "yG5") return &p.platformCog[1];
  if (name == "zG5") return &p.platformCog[2];
  if (name == "g") return &p.gravity;
  if (name.rfind("chain", 0) == 0 && name.size() > 7 && name[6] == '.' && name[5] >= '1' && name[5] <= '3') {
    chain = name[5] - '1';
    return chainField(p.chain[chain], name.substr(7));
  }
  return chainField(p.chain[0], name);
}

void requireFinite(const std::string& name, double value) {
  if (!std::isfinite(value)) throw core::InvalidInputError("rrrur3 parameter '" + name + "': non-finite value");
}

}  // namespace

Parameters Parameters::thesis() {
  Parameters p;
  const double beta10[kChains] = {0.0, 120.0, 240.0};
  const double beta1615[kChains] = {180.0, 300.0, 60.0};
  for (int i = 0; i < kChains; ++i) {
    ChainParameters& c = p.chain[i];
    c.beta10 = beta10[i] * kDeg;
    c.h21 = 195.0 * kMm;
    c.beta32 = 90.0 * kDeg;
    c.h43 = 37.5 * kMm;
    c.h65 = 50.0 * kMm;
    c.h87 = 150.0 * kMm;
    c.h109 = 150.0 * kMm;
    c.h1312 = 100.0 * kMm;
    c.h1514 = 57.735 * kMm;
    c.beta1615 = beta1615[i] * kDeg;
    c.beta1716 = 180.0 * kDeg;
    c.mass = {0.0402, 0.0781, 0.0943, 0.0622};
    c.cog = {Eigen::Vector3d(0.0, 28.0, 9.1) * kMm, Eigen::Vector3d(0.0, 83.2, 0.0) * kMm,
             Eigen::Vector3d(0.0, 96.2, 0.0) * kMm, Eigen::Vector3d(0.0, 57.6, 0.0) * kMm};
    c.r57 = Eigen::Vector3d(0.0, 50.0, 10.0) * kMm;
    c.linkRadius = 5.0 * kMm;
  }
  p.platformMass = 0.0402;
  p.platformCog = Eigen::Vector3d(0.0, 28.0, 9.1) * kMm;
  p.gravity = 9.81;
  return p;
}

const std::vector<std::string>& Parameters::setNames() {
  static const std::vector<std::string> names = {"default", "thesis"};
  return names;
}

Parameters Parameters::named(const std::string& set) {
  Parameters p = thesis();
  if (set == "thesis") {
    p.thesisZ57 = true;
    p.platformCogAtCentre = true;
  } else if (set != "default") {
    throw core::InvalidInputError("rrrur3: unknown parameter set '" + set + "' (default, thesis)");
  }
  return p;
}

void Parameters::set(const std::string& name, double value) {
  requireFinite(name, value);
  if (name == "thesis_z57") { thesisZ57 = value != 0.0; return; }
  if (name == "platform_cog_at_centre") { platformCogAtCentre = value != 0.0; return; }
  if (name == "fe_world_fixed") { feWorldFixed = value != 0.0; return; }
  int chainIndex = -1;
  double* storage = field(*this, name, chainIndex);
  if (!storage) throw core::InvalidInputError("rrrur3: unknown parameter '" + name + "'");
  *storage = value;
  const bool chainWide = chainIndex < 0 && chainField(chain[0], name) != nullptr;
  if (chainWide)
    for (int i = 1; i < kChains; ++i) *chainField(chain[i], name) = value;
}

double Parameters::get(const std::string& name) const {
  if (name == "thesis_z57") return thesisZ57;
  if (name == "platform_cog_at_centre") return platformCogAtCentre;
  if (name == "fe_world_fixed") return feWorldFixed;
  int chainIndex = -1;
  const double* storage = field(*this, name, chainIndex);
  if (!storage) throw core::InvalidInputError("rrrur3: unknown parameter '" + name + "'");
  return *storage;
}

std::string Parameters::unit(const std::string& name) {
  if (name == "thesis_z57" || name == "platform_cog_at_centre" || name == "fe_world_fixed") return "1";
  if (name == "g") return "m/s2";
  if (name == "m5") return "kg";
  if (name == "xG5" || name == "yG5" || name == "zG5") return "m";
  int chain = -1;
  Parameters probe;
  if (!field(probe, name, chain)) throw core::InvalidInputError("rrrur3: unknown parameter '" + name + "'");
  const std::string symbol = chain < 0 ? name : name.substr(7);  // "chain2.beta32" -> "beta32"
  if (symbol.rfind("beta", 0) == 0) return "rad";                // the angles of Table 2.6.1
  if (symbol.size() == 2 && symbol[0] == 'm') return "kg";       // m1 ... m4
  return "m";                                                     // lengths, levers, centres of mass
}

std::vector<std::string> Parameters::names() {
  std::vector<std::string> all = {"m5", "xG5", "yG5", "zG5", "g", "thesis_z57", "platform_cog_at_centre",
                                  "fe_world_fixed"};
  for (const auto& s : chainSymbols()) all.push_back(s);
  for (int i = 1; i <= kChains; ++i)
    for (const auto& s : chainSymbols()) all.push_back("chain" + std::to_string(i) + "." + s);
  return all;
}

Eigen::Matrix<double, 6, 1> thesisExternalLoad() {
  Eigen::Matrix<double, 6, 1> fe;
  fe << 0.0, 0.0, 2.0, 0.0, 0.0, 0.5;
  return fe;
}

}  // namespace mechsim::rrrur3
