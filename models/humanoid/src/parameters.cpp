#include "mechsim/humanoid/parameters.hpp"

#include <cmath>
#include <functional>
#include <set>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <yaml-cpp/yaml.h>

#include "mechsim/core/error.hpp"

namespace mechsim::humanoid {

using core::InvalidInputError;

const std::array<std::string, kBodyCount>& bodyNames() {
  static const std::array<std::string, kBodyCount> names = {
      "pelvis",          "left.hip_link",       "left.thigh",     "left.shank",      "left.ankle_ghost",
      "left.ankle",      "left.foot",           "left.toes",      "right.hip_link",  "right.thigh",
      "right.shank",     "right.ankle_ghost",   "right.ankle",    "right.foot",      "right.toes",
      "torso_lower",     "torso_upper",         "left.shoulder_link", "left.upper_arm", "left.forearm",
      "right.shoulder_link", "right.upper_arm", "right.forearm"};
  return names;
}

namespace {

int bodyIndex(const std::string& name) {
  const auto& n = bodyNames();
  for (int i = 0; i < kBodyCount; ++i)
    if (n[static_cast<std::size_t>(i)] == name) return i;
  return -1;
}

// humanoid.md §6.2 masses and humanoid.md §6.3 principal inertias, one side (the right side copies them).
struct TableRow {
  const char* name;
  double mass, ixx, iyy, izz;
};
constexpr TableRow kTable[] = {
    {"pelvis", 5.5020, 3.894e-2, 3.126e-2, 3.548e-2},   {"hip_link", 0.6000, 3.650e-4, 4.800e-4, 3.650e-4},
    {"thigh", 8.4960, 1.997e-1, 1.997e-1, 4.096e-2},    {"shank", 2.5980, 1.930e-2, 1.840e-2, 3.149e-3},
    {"ankle_ghost", 0.0, 0.0, 0.0, 0.0},                {"ankle", 0.1644, 7.843e-5, 7.843e-5, 7.398e-5},
    {"foot", 0.5343, 4.007e-4, 1.042e-3, 1.362e-3},     {"toes", 0.1233, 8.734e-5, 1.196e-4, 1.987e-4},
    {"torso_lower", 9.7980, 9.325e-2, 5.888e-2, 8.791e-2}, {"torso_upper", 12.5400, 1.652e-1, 6.642e-2, 1.399e-1},
    {"shoulder_link", 0.6000, 3.650e-4, 4.800e-4, 3.650e-4}, {"upper_arm", 1.6260, 9.240e-3, 8.231e-3, 2.840e-3},
    {"forearm", 1.3380, 6.498e-3, 5.991e-3, 1.249e-3}};

std::string unsided(const std::string& name) {
  for (const char* prefix : {"left.", "right."})
    if (name.rfind(prefix, 0) == 0) return name.substr(std::string(prefix).size());
  return name;
}

void validateBody(const std::string& key, const BodyParameters& b) {
  auto fail = [&](const std::string& why) { throw InvalidInputError("humanoid parameters: " + key + ": " + why); };
  if (!std::isfinite(b.mass) || b.mass < 0.0) fail("mass must be finite and >= 0");
  if (b.mass == 0.0) {
    if (b.inertia.norm() != 0.0) fail("a massless body must have zero inertia");
    return;
  }
  const Eigen::Vector3d d = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(b.inertia).eigenvalues();
  const double tol = 1e-12 * std::max(1.0, d.maxCoeff());
  if (d.minCoeff() < -tol) fail("inertia is not positive semidefinite");
  if (d[0] + d[1] < d[2] - tol) fail("principal moments violate the triangle inequality");
}

BodyParameters mirrored(BodyParameters b) {
  b.com.y() = -b.com.y();
  b.inertia(0, 1) = b.inertia(1, 0) = -b.inertia(0, 1);
  b.inertia(1, 2) = b.inertia(2, 1) = -b.inertia(1, 2);
  return b;
}

double scalar(const std::string& key, const std::vector<double>& v) {
  if (v.size() != 1) throw InvalidInputError("humanoid parameters: " + key + ": expects one value, got " +
                                             std::to_string(v.size()));
  if (!std::isfinite(v[0])) throw InvalidInputError("humanoid parameters: " + key + ": non-finite value");
  return v[0];
}

double positive(const std::string& key, const std::vector<double>& v) {
  const double x = scalar(key, v);
  if (!(x > 0.0)) throw InvalidInputError("humanoid parameters: " + key + ": must be > 0");
  return x;
}

double nonNegative(const std::string& key, const std::vector<double>& v) {
  const double x = scalar(key, v);
  if (x < 0.0) throw InvalidInputError("humanoid parameters: " + key + ": must be >= 0");
  return x;
}

bool flag(const std::string& key, const std::vector<double>& v) {
  const double x = scalar(key, v);
  if (x != 0.0 && x != 1.0) throw InvalidInputError("humanoid parameters: " + key + ": must be 0 or 1");
  return x == 1.0;
}

// Words allowed in a parameter file for the enumeration keys.
std::optional<double> enumerationValue(const std::string& key, const std::string& word) {
  static const std::map<std::string, std::map<std::string, double>> words = {
      {"id.mode", {{"physical", 0}, {"thesis", 1}}},
      {"id.tdot", {{"correct", 0}, {"thesis", 1}}},
      {"ik.foot_point", {{"ankle", 0}, {"toe_cg", 1}}},
      {"left.toe.locked", {{"true", 1}, {"false", 0}}},
      {"right.toe.locked", {{"true", 1}, {"false", 0}}}};
  const auto k = words.find(key);
  if (k == words.end()) return std::nullopt;
  const auto w = k->second.find(word);
  if (w == k->second.end()) return std::nullopt;
  return w->second;
}

}  // namespace

HumanoidParameters HumanoidParameters::defaults() {
  HumanoidParameters p;
  for (int i = 0; i < kBodyCount; ++i) {
    const std::string base = unsided(bodyNames()[static_cast<std::size_t>(i)]);
    for (const auto& row : kTable)
      if (base == row.name) {
        p.bodies[static_cast<std::size_t>(i)].mass = row.mass;
        p.bodies[static_cast<std::size_t>(i)].inertia = Eigen::Vector3d(row.ixx, row.iyy, row.izz).asDiagonal();
      }
  }
  return p;
}

HumanoidParameters HumanoidParameters::thesisSet() {
  HumanoidParameters p = defaults();
  p.idMode = IdMode::thesis;
  return p;
}

void HumanoidParameters::set(const std::string& key, const std::vector<double>& v, bool mirror) {
  const std::map<std::string, double*> lengths = {
      {"geom.y21", &y21},          {"geom.y43", &y43},        {"geom.z65", &z65},          {"geom.z87", &z87},
      {"geom.z1110", &z1110},      {"geom.z1312", &z1312},    {"geom.x1413", &x1413},      {"geom.xgp", &xgp},
      {"geom.up.z10", &up_z10},    {"geom.up.z32", &up_z32},  {"geom.up.z54", &up_z54},    {"geom.up.x65", &up_x65},
      {"geom.up.x87", &up_x87},    {"geom.up.z109", &up_z109}, {"geom.up.y1211", &up_y1211},
      {"physical.ds_length", &dsLength}, {"sole.heel", &soleHeel}, {"sole.toe", &soleToe},
      {"sole.half_width", &soleHalfWidth}, {"ik.singular_tol", &ikSingularTol},
      {"zyz.singular_tol", &zyzSingularTol}, {"gravity", &gravity}};
  if (auto it = lengths.find(key); it != lengths.end()) {
    *it->second = key == "gravity" ? nonNegative(key, v) : positive(key, v);
    return;
  }
  if (key == "geom.z10") { z10 = scalar(key, v); return; }
  if (key == "contact.friction") { friction = nonNegative(key, v); return; }
  if (key == "contact.min_normal_force") { minNormalForce = nonNegative(key, v); return; }
  if (key == "thesis.force") { thesisForce = scalar(key, v); return; }
  if (key == "left.toe.lock_value") { leftToeLockValue = scalar(key, v); return; }
  if (key == "right.toe.lock_value") { rightToeLockValue = scalar(key, v); return; }
  if (key == "left.toe.locked") { leftToeLocked = flag(key, v); return; }
  if (key == "right.toe.locked") { rightToeLocked = flag(key, v); return; }
  if (key == "id.mode") { idMode = flag(key, v) ? IdMode::thesis : IdMode::physical; return; }
  if (key == "id.tdot") { thesisTdot = flag(key, v); return; }
  if (key == "ik.foot_point") { ikFootPoint = flag(key, v) ? FootPoint::toeCg : FootPoint::ankle; return; }
  if (key == "thesis.force_offset") {
    if (v.size() != 3) throw InvalidInputError("humanoid parameters: thesis.force_offset: expects 3 values");
    thesisForceOffset = Eigen::Vector3d(v[0], v[1], v[2]);
    return;
  }
  if (key == "mass.total") {
    const double total = positive(key, v);
    double current = 0.0;
    for (const auto& b : bodies) current += b.mass;
    for (auto& b : bodies) {
      b.mass *= total / current;
      b.inertia *= total / current;
    }
    return;
  }
  // body.<name>.<field>
  if (key.rfind("body.", 0) == 0) {
    const auto dot = key.rfind('.');
    const std::string name = key.substr(5, dot - 5), field = key.substr(dot + 1);
    const int i = bodyIndex(name);
    if (i < 0) throw InvalidInputError("humanoid parameters: " + key + ": unknown body '" + name + "'");
    BodyParameters b = bodies[static_cast<std::size_t>(i)];
    if (field == "mass") {
      b.mass = scalar(key, v);
    } else if (field == "com") {
      if (v.size() != 3) throw InvalidInputError("humanoid parameters: " + key + ": expects 3 values (x, y, z)");
      b.com = Eigen::Vector3d(v[0], v[1], v[2]);
      b.comGiven = true;
    } else if (field == "inertia") {
      if (v.size() != 6)
        throw InvalidInputError("humanoid parameters: " + key + ": expects 6 values (xx, yy, zz, xy, xz, yz)");
      b.inertia << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
    } else {
      throw InvalidInputError("humanoid parameters: " + key + ": unknown field '" + field +
                              "' (mass, com or inertia)");
    }
    if (!b.com.allFinite() || !b.inertia.allFinite())
      throw InvalidInputError("humanoid parameters: " + key + ": non-finite value");
    validateBody(key, b);
    bodies[static_cast<std::size_t>(i)] = b;
    if (mirror && name.rfind("left.", 0) == 0)
      bodies[static_cast<std::size_t>(bodyIndex("right." + name.substr(5)))] = mirrored(b);
    return;
  }
  throw InvalidInputError("humanoid parameters: unknown key '" + key + "'");
}

void HumanoidParameters::loadFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InvalidInputError("humanoid parameters: " + path + ": " + e.what());
  }
  if (!root.IsMap()) throw InvalidInputError("humanoid parameters: " + path + ": expected a map of key: value");
  struct Entry {
    std::string key;
    std::vector<double> value;
    int line;
  };
  std::vector<Entry> entries;
  for (const auto& kv : root) {
    Entry e{kv.first.as<std::string>(), {}, kv.first.Mark().line + 1};
    auto where = [&] { return "humanoid parameters: " + path + ":" + std::to_string(e.line) + ": " + e.key + ": "; };
    try {
      if (kv.second.IsSequence()) {
        for (const auto& x : kv.second) e.value.push_back(x.as<double>());
      } else if (auto w = enumerationValue(e.key, kv.second.as<std::string>())) {
        e.value.push_back(*w);
      } else {
        e.value.push_back(kv.second.as<double>());
      }
    } catch (const YAML::Exception&) {
      throw InvalidInputError(where() + "not a number or list of numbers");
    }
    entries.push_back(std::move(e));
  }
  std::set<std::string> givenRight;
  for (const auto& e : entries)
    if (e.key.rfind("body.right.", 0) == 0) givenRight.insert(e.key.substr(11));
  auto apply = [&](const Entry& e) {
    try {
      // A left key mirrors unless the file gives the right key too.
      const bool mirror = e.key.rfind("body.left.", 0) != 0 || givenRight.count(e.key.substr(10)) == 0;
      set(e.key, e.value, mirror);
    } catch (const InvalidInputError& err) {
      throw InvalidInputError(path + ":" + std::to_string(e.line) + ": " + err.what());
    }
  };
  for (const auto& e : entries)
    if (e.key == "mass.total") apply(e);
  for (const auto& e : entries)
    if (e.key != "mass.total") apply(e);
}

std::string HumanoidParameters::echo() const {
  std::ostringstream os;
  os.precision(17);
  os << "geom.y21: " << y21 << "\ngeom.y43: " << y43 << "\ngeom.z65: " << z65 << "\ngeom.z87: " << z87
     << "\ngeom.z1110: " << z1110 << "\ngeom.z1312: " << z1312 << "\ngeom.x1413: " << x1413
     << "\ngeom.xgp: " << xgp << "\ngeom.z10: " << z10 << "\ngeom.up.z10: " << up_z10
     << "\ngeom.up.z32: " << up_z32 << "\ngeom.up.z54: " << up_z54 << "\ngeom.up.x65: " << up_x65
     << "\ngeom.up.x87: " << up_x87 << "\ngeom.up.z109: " << up_z109 << "\ngeom.up.y1211: " << up_y1211 << "\n";
  for (int i = 0; i < kBodyCount; ++i) {
    const auto& b = bodies[static_cast<std::size_t>(i)];
    const std::string n = "body." + bodyNames()[static_cast<std::size_t>(i)];
    os << n << ".mass: " << b.mass << "\n";
    if (b.comGiven) os << n << ".com: [" << b.com.x() << ", " << b.com.y() << ", " << b.com.z() << "]\n";
    os << n << ".inertia: [" << b.inertia(0, 0) << ", " << b.inertia(1, 1) << ", " << b.inertia(2, 2) << ", "
       << b.inertia(0, 1) << ", " << b.inertia(0, 2) << ", " << b.inertia(1, 2) << "]\n";
  }
  os << "gravity: " << gravity << "\nleft.toe.locked: " << leftToeLocked << "\nright.toe.locked: " << rightToeLocked
     << "\nleft.toe.lock_value: " << leftToeLockValue << "\nright.toe.lock_value: " << rightToeLockValue
     << "\nik.singular_tol: " << ikSingularTol << "\nik.foot_point: " << (ikFootPoint == FootPoint::ankle ? "ankle" : "toe_cg")
     << "\nzyz.singular_tol: " << zyzSingularTol << "\nid.mode: " << (idMode == IdMode::physical ? "physical" : "thesis")
     << "\nid.tdot: " << (thesisTdot ? "thesis" : "correct") << "\nthesis.force: " << thesisForce
     << "\nthesis.force_offset: [" << thesisForceOffset.x() << ", " << thesisForceOffset.y() << ", "
     << thesisForceOffset.z() << "]\nphysical.ds_length: " << dsLength << "\nsole.heel: " << soleHeel
     << "\nsole.toe: " << soleToe << "\nsole.half_width: " << soleHalfWidth << "\ncontact.friction: " << friction
     << "\ncontact.min_normal_force: " << minNormalForce << "\n";
  return os.str();
}

}  // namespace mechsim::humanoid
