#include "mechsim/rus6/parameters.hpp"

#include <cmath>
#include <functional>
#include <sstream>

#include "mechsim/core/error.hpp"
#include "mechsim/core/rigid_body.hpp"

namespace mechsim::rus6 {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kDependentTolerance = 1e-12;  // rus6.md §4.5, m

void updateDependentArms(Parameters& p) {
  for (LegGeometry& leg : p.legs) {
    leg.la = p.dG2;
    leg.lb = leg.d6 - p.dG2;
    leg.lc = p.dG3;
    leg.ld = leg.d9 - p.dG3;
    leg.le = leg.d14;
  }
}

Parameters thesisSet() {
  Parameters p;
  p.setName = "thesis";
  // §2.2.3 table (δ_4^3 printed without its degree sign: erratum T9).
  const double delta2[kLegs] = {15, 105, 135, 225, 255, 345};
  const double delta4[kLegs] = {60, -60, 60, -60, 60, -60};
  const double delta13[kLegs] = {45, 75, 165, 195, 285, 315};
  for (int i = 0; i < kLegs; ++i) {
    LegGeometry& leg = p.legs[i];
    leg.d3 = 0.15;
    leg.d6 = 0.15;
    leg.d9 = 0.3;
    leg.d14 = 0.15;
    leg.delta2 = delta2[i] * kDeg;
    leg.delta4 = delta4[i] * kDeg;
    leg.delta13 = delta13[i] * kDeg;
  }
  p.dG2 = 0.075;
  p.dG3 = 0.15;
  updateDependentArms(p);
  p.m2 = 2;
  p.m3 = 3;
  p.mp = 4;
  p.mc = 5;
  p.I25 = Eigen::Vector3d(1e-4, 3.8e-3, 3.8e-3).asDiagonal();
  p.I38 = Eigen::Vector3d(1.5e-4, 2.2575e-2, 2.2575e-2).asDiagonal();
  p.Ipp << 1e-2, -4.5e-2, -5.6e-2,  //
      -4.5e-2, 3.8e-2, -5.7e-1,     //
      -5.6e-2, -5.7e-1, 3.8e-2;
  p.Icp = Eigen::Vector3d(2.5e-3, 5e-3, 5e-3).asDiagonal();
  p.lt = {0, 0, 0.15};
  p.lf = {0, 0, 0.075};
  p.g = 9.81;  // M1
  return p;
}

Parameters defaultSet() {
  Parameters p = thesisSet();
  p.setName = "default";
  // I2: the axial (small) moment on local y, along which the links lie.
  p.I25 = Eigen::Vector3d(3.8e-3, 1e-4, 3.8e-3).asDiagonal();
  p.I38 = Eigen::Vector3d(2.2575e-2, 1.5e-4, 2.2575e-2).asDiagonal();
  // I1: uniform disc, m = 4 kg, r = 0.15 m.
  p.Ipp = Eigen::Vector3d(0.0225, 0.0225, 0.045).asDiagonal();
  return p;
}

// A named scalar slot and its SI unit. `dependents` marks primaries whose change recomputes the
// moment arms.
struct Slot {
  std::string name;
  std::function<double&(Parameters&)> ref;
  const char* unit;
  bool dependents = false;
};

const char* const kAxes = "xyz";

std::vector<Slot> makeSlots() {
  std::vector<Slot> s;
  auto scalar = [&](const std::string& name, double Parameters::*m, const char* unit, bool dependents = false) {
    s.push_back({name, [m](Parameters& p) -> double& { return p.*m; }, unit, dependents});
  };
  scalar("g", &Parameters::g, "m/s2");
  scalar("f_t", &Parameters::ft, "N");
  scalar("m_t", &Parameters::mt, "N.m");
  scalar("m2", &Parameters::m2, "kg");
  scalar("m3", &Parameters::m3, "kg");
  scalar("m_p", &Parameters::mp, "kg");
  scalar("m_c", &Parameters::mc, "kg");
  scalar("d_G2", &Parameters::dG2, "m", true);
  scalar("d_G3", &Parameters::dG3, "m", true);
  const std::pair<const char*, double LegGeometry::*> legFields[] = {
      {"d3", &LegGeometry::d3},         {"d6", &LegGeometry::d6},       {"d9", &LegGeometry::d9},
      {"d14", &LegGeometry::d14},       {"delta2", &LegGeometry::delta2}, {"delta4", &LegGeometry::delta4},
      {"delta13", &LegGeometry::delta13}, {"l_a", &LegGeometry::la},    {"l_b", &LegGeometry::lb},
      {"l_c", &LegGeometry::lc},        {"l_d", &LegGeometry::ld},      {"l_e", &LegGeometry::le}};
  for (int i = 0; i < kLegs; ++i)
    for (const auto& [field, member] : legFields) {
      const std::string f = field;
      const bool dependents = f == "d6" || f == "d9" || f == "d14";
      s.push_back({"leg" + std::to_string(i + 1) + "." + f,
                   [i, member = member](Parameters& p) -> double& { return p.legs[i].*member; },
                   f.rfind("delta", 0) == 0 ? "rad" : "m", dependents});
    }
  const std::pair<const char*, Eigen::Matrix3d Parameters::*> tensors[] = {
      {"I25", &Parameters::I25}, {"I38", &Parameters::I38}, {"I_pp", &Parameters::Ipp}, {"I_cp", &Parameters::Icp}};
  for (const auto& [tensor, member] : tensors)
    for (int r = 0; r < 3; ++r)
      for (int c = r; c < 3; ++c)
        s.push_back({std::string(tensor) + "." + kAxes[r] + kAxes[c],
                     [member = member, r, c](Parameters& p) -> double& { return (p.*member)(r, c); }, "kg.m2"});
  const std::pair<const char*, Eigen::Vector3d Parameters::*> points[] = {{"l_t", &Parameters::lt},
                                                                          {"l_f", &Parameters::lf}};
  for (const auto& [point, member] : points)
    for (int k = 0; k < 3; ++k)
      s.push_back({std::string(point) + "." + kAxes[k],
                   [member = member, k](Parameters& p) -> double& { return (p.*member)[k]; }, "m"});
  const std::pair<const char*, double Thresholds::*> thresholds[] = {
      {"eps_K", &Thresholds::epsK}, {"eps_D", &Thresholds::epsD}, {"eps_U", &Thresholds::epsU},
      {"eps_S", &Thresholds::epsS}, {"eps_II", &Thresholds::epsII}};
  for (const auto& [name, member] : thresholds)
    s.push_back({name, [member = member](Parameters& p) -> double& { return p.eps.*member; }, "1"});
  return s;
}

const std::vector<Slot>& slots() {
  static const std::vector<Slot> table = makeSlots();
  return table;
}

const Slot* findSlot(const std::string& name) {
  for (const Slot& s : slots())
    if (s.name == name) return &s;
  return nullptr;
}

bool isLegField(const std::string& name) { return findSlot("leg1." + name) != nullptr; }

[[noreturn]] void unknown(const std::string& name) {
  throw core::InvalidInputError("rus6: unknown parameter '" + name +
                                "' (see parameterNames(); per-leg values are 'leg{1..6}.<name>')");
}

}  // namespace

const std::vector<std::string>& parameterSetNames() {
  static const std::vector<std::string> names = {"default", "thesis"};
  return names;
}

Parameters parameterSet(const std::string& name) {
  if (name == "default") return defaultSet();
  if (name == "thesis") return thesisSet();
  throw core::InvalidInputError("rus6: unknown parameter set '" + name + "' (known: 'default', 'thesis')");
}

std::string parameterUnit(const std::string& name) {
  const Slot* slot = isLegField(name) ? findSlot("leg1." + name) : findSlot(name);
  if (!slot) unknown(name);
  return slot->unit;
}

std::vector<std::string> parameterNames() {
  std::vector<std::string> names;
  for (const Slot& s : slots()) names.push_back(s.name);
  for (const Slot& s : slots())
    if (s.name.rfind("leg1.", 0) == 0) names.push_back(s.name.substr(5));
  return names;
}

void setParameter(Parameters& p, const std::string& name, double value) {
  if (!std::isfinite(value)) {
    std::ostringstream os;
    os << "rus6: parameter '" << name << "' must be finite, got " << value;
    throw core::InvalidInputError(os.str());
  }
  if (isLegField(name)) {  // the same value for every leg
    for (int i = 1; i <= kLegs; ++i) setParameter(p, "leg" + std::to_string(i) + "." + name, value);
    return;
  }
  const Slot* slot = findSlot(name);
  if (!slot) unknown(name);
  slot->ref(p) = value;
  const auto dot = name.find('.');
  if (name[0] == 'I' && dot != std::string::npos && name[dot + 1] != name[dot + 2]) {  // symmetric
    const int r = static_cast<int>(std::string(kAxes).find(name[dot + 1]));
    const int c = static_cast<int>(std::string(kAxes).find(name[dot + 2]));
    Eigen::Matrix3d& I = name.compare(0, dot, "I25") == 0   ? p.I25
                         : name.compare(0, dot, "I38") == 0 ? p.I38
                         : name.compare(0, dot, "I_pp") == 0 ? p.Ipp
                                                             : p.Icp;
    I(c, r) = value;
  }
  if (slot->dependents) updateDependentArms(p);
}

double getParameter(const Parameters& p, const std::string& name) {
  Parameters copy = p;  // slots hand out references to a mutable set
  const Slot* slot = findSlot(isLegField(name) ? "leg1." + name : name);
  if (!slot) unknown(name);
  return slot->ref(copy);
}

void validate(const Parameters& p) {
  auto fail = [](const std::string& what) { throw core::InvalidInputError("rus6 parameters: " + what); };
  auto number = [](double x) {
    std::ostringstream os;
    os.precision(15);
    os << x;
    return os.str();
  };
  for (int i = 0; i < kLegs; ++i) {
    const LegGeometry& leg = p.legs[i];
    const std::string at = "leg " + std::to_string(i + 1) + ": ";
    const std::pair<const char*, double> lengths[] = {{"d3", leg.d3}, {"d6", leg.d6}, {"d9", leg.d9}, {"d14", leg.d14}};
    for (const auto& [name, value] : lengths)
      if (!(value > 0)) fail(at + name + " = " + number(value) + " m must be > 0");
    const std::tuple<const char*, double, double, const char*> dependent[] = {
        {"l_a", leg.la, p.dG2, "d_G2"},
        {"l_b", leg.lb, leg.d6 - p.dG2, "d6 - d_G2"},
        {"l_c", leg.lc, p.dG3, "d_G3"},
        {"l_d", leg.ld, leg.d9 - p.dG3, "d9 - d_G3"},
        {"l_e", leg.le, leg.d14, "d14"}};
    for (const auto& [name, value, expected, formula] : dependent)
      if (!(std::abs(value - expected) <= kDependentTolerance))
        fail(at + name + " = " + number(value) + " m but " + formula + " = " + number(expected) +
             " m (dependent values must agree within 1e-12 m)");
  }
  const std::pair<const char*, double> masses[] = {{"m2", p.m2}, {"m3", p.m3}, {"m_p", p.mp}, {"m_c", p.mc}};
  for (const auto& [name, value] : masses)
    if (!(value > 0)) fail(std::string(name) + " = " + number(value) + " kg must be > 0");
  const std::pair<const char*, const Eigen::Matrix3d*> tensors[] = {
      {"I25", &p.I25}, {"I38", &p.I38}, {"I_pp", &p.Ipp}, {"I_cp", &p.Icp}};
  for (const auto& [name, I] : tensors)
    if ((*I - I->transpose()).cwiseAbs().maxCoeff() > 1e-12 * I->cwiseAbs().maxCoeff())
      fail(std::string(name) + " is not symmetric");
  if (!(p.g >= 0)) fail("g = " + number(p.g) + " m/s^2 must be >= 0 (gravity acts along world -z)");
  const std::pair<const char*, double> eps[] = {{"eps_K", p.eps.epsK}, {"eps_D", p.eps.epsD},
                                                {"eps_U", p.eps.epsU}, {"eps_S", p.eps.epsS},
                                                {"eps_II", p.eps.epsII}};
  for (const auto& [name, value] : eps)
    if (!(value > 0 && value < 1)) fail(std::string(name) + " = " + number(value) + " must lie in (0, 1) (a relative threshold)");
}

void requirePhysicalInertias(const Parameters& p) {
  const std::string refused = "rus6 forward dynamics refused for parameter set '" + p.setName + "': ";
  const std::tuple<const char*, const Eigen::Matrix3d*, const char*> tensors[] = {
      {"crank inertia I25", &p.I25, "diag(3.8e-3, 1e-4, 3.8e-3) kg.m^2"},
      {"rod inertia I38", &p.I38, "diag(2.2575e-2, 1.5e-4, 2.2575e-2) kg.m^2"},
      {"platform inertia I_pp", &p.Ipp, "uniform disc, diag(0.0225, 0.0225, 0.045) kg.m^2"},
      {"body c inertia I_cp", &p.Icp, "diag(2.5e-3, 5e-3, 5e-3) kg.m^2"}};
  for (const auto& [name, I, physical] : tensors) {
    try {
      core::requirePhysicalInertia(*I, name);
    } catch (const core::InvalidInputError& e) {
      const std::string verbatim = p.setName == "thesis" ? " (verbatim from the RUS thesis §3.12)" : "";
      std::string why = e.what();
      why.insert(std::string(name).size(), verbatim);
      const bool indefinite = why.find("positive definite") != std::string::npos;
      throw core::InvalidInputError(refused + why +
                                    (indefinite ? ", so the mass matrix is indefinite" : ", so no real body has it") +
                                    ". Use parameter set 'default' (" + physical + ") or supply a physical " +
                                    name + ".");
    }
  }
}

}  // namespace mechsim::rus6
