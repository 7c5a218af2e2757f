#include "mechanism_support.hpp"

#include <algorithm>
#include <cmath>

#include "text.hpp"

namespace mechsim::conformance {

std::string describeSample(const MechanismDescription& d, const std::vector<TaskState>& samples, int index) {
  std::string s = "sample " + std::to_string(index) + " (";
  const auto& x = samples[static_cast<std::size_t>(index)].position;
  for (Eigen::Index i = 0; i < x.size() && i < 6; ++i)
    s += (i ? ", " : "") + (static_cast<std::size_t>(i) < d.taskCoordinates.size() ? d.taskCoordinates[i].name : "?") +
         " = " + str(x[i]);
  return s + (x.size() > 6 ? ", …)" : ")");
}

std::string outcomeError(const std::string& call, const Outcome& o) {
  if (o) return {};
  return call + " failed (" + toString(o.status) + "): " + o.message;
}

int acceptedCount(const Mechanism& m) { return static_cast<int>(m.samples().size()) - m.rejectedSamples(); }

double relativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() == 0) return 0.0;
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

std::vector<std::pair<int, int>> rateCoordinates(const MechanismDescription& d) {
  std::vector<std::pair<int, int>> pairs;
  const auto& q = d.positionCoordinates;
  const auto& v = d.velocityCoordinates;
  for (std::size_t j = 0; j < v.size(); ++j) {
    if (q.size() == v.size()) {
      pairs.emplace_back(static_cast<int>(j), static_cast<int>(j));
      continue;
    }
    for (std::size_t i = 0; i < q.size(); ++i)
      if (q[i].name == v[j].name) pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
  }
  return pairs;
}

namespace {

// Time step of the path: small against the sample's own velocity and acceleration, so x moves ~1e-3
// of a unit; Richardson then leaves truncation ~1e-12 while round-off stays ~ε/h² ≈ 1e-9.
double pathStep(const TaskState& s) {
  const double rate = s.velocity.size() ? s.velocity.cwiseAbs().maxCoeff() : 0.0;
  const double accel = s.acceleration.size() ? s.acceleration.cwiseAbs().maxCoeff() : 0.0;
  return 1e-3 / std::max({1.0, rate, std::sqrt(accel)});
}

std::string ikAt(Mechanism& m, const TaskState& s, double t, Eigen::VectorXd& q) {
  TaskState p;
  p.position = s.position + t * s.velocity + 0.5 * t * t * s.acceleration;
  p.velocity = s.velocity + t * s.acceleration;
  p.acceleration = s.acceleration;
  JointState j;
  if (auto e = outcomeError("inverseKinematics at t = " + str(t) + " s on the path", m.inverseKinematics(p, {}, j));
      !e.empty())
    return e;
  q = j.q;
  return {};
}

}  // namespace

std::string pathDerivatives(Mechanism& m, const TaskState& sample, PathDerivatives& out) {
  const double h = pathStep(sample);
  Eigen::VectorXd qm, qmh, q0, qph, qp;
  for (auto [t, q] : {std::pair{-h, &qm}, {-h / 2, &qmh}, {0.0, &q0}, {h / 2, &qph}, {h, &qp}})
    if (auto e = ikAt(m, sample, t, *q); !e.empty()) return e;
  const Eigen::VectorXd d1h = (qp - qm) / (2 * h), d1half = (qph - qmh) / h;
  const Eigen::VectorXd d2h = (qp - 2 * q0 + qm) / (h * h), d2half = (qph - 2 * q0 + qmh) / (h * h / 4);
  out.qdot = (4 * d1half - d1h) / 3;
  out.qddot = (4 * d2half - d2h) / 3;
  out.h = h;
  return {};
}

std::string dynamicsState(Mechanism& m, const TaskState& sample, JointState& joints) {
  if (auto e = outcomeError("inverseKinematics", m.inverseKinematics(sample, {}, joints)); !e.empty()) return e;
  if (joints.q.size() != joints.v.size()) return {};
  PathDerivatives fd;
  if (auto e = pathDerivatives(m, sample, fd); !e.empty()) return e;
  joints.v = fd.qdot;
  return {};
}

std::string daeInputs(const DaeModel& dae, const Eigen::VectorXd& efforts, const Eigen::VectorXd& loads,
                      Eigen::VectorXd& u) {
  const auto n = dae.inputSize();
  if (n == efforts.size() + loads.size()) {
    u.resize(n);
    u << efforts, loads;
  } else if (n == efforts.size()) {
    u = efforts;
  } else {
    return "dae()->inputSize() is " + std::to_string(n) + ", neither the number of efforts (" +
           std::to_string(efforts.size()) + ") nor efforts + external loads (" +
           std::to_string(efforts.size() + loads.size()) + ")";
  }
  return {};
}

}  // namespace mechsim::conformance
