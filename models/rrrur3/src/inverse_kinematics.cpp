#include "mechsim/rrrur3/inverse_kinematics.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "mechsim/core/rotations.hpp"
#include "mechsim/rrrur3/chain_kinematics.hpp"
#include "mechsim/rrrur3/errors.hpp"

namespace mechsim::rrrur3 {

double wrapAngle(double angle) {
  double a = std::remainder(angle, 2.0 * M_PI);  // [−π, π]
  if (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

namespace {

// The branch-independent part of rrrur3.md §5.1 (steps 1–3) for one chain and pose.
struct ChainIkSetup {
  int chain;
  const ChainGeometry* g;
  Eigen::Matrix3d N;
  Eigen::Vector3d o1413;
  double cA, sA;  // sA = |sin A|
};

ChainIkSetup setup(const Model& model, int chain, const PlatformPose& pose) {
  if (!pose.P.allFinite() || !pose.R.allFinite())
    throw core::InvalidInputError("rrrur3 IK: chain " + std::to_string(chain + 1) + ": non-finite platform pose");
  ChainIkSetup s{chain, &model.chain[chain], {}, {}, 0.0, 0.0};
  const Eigen::Matrix3d R14 = pose.R * s.g->R17in14.transpose();
  s.o1413 = pose.P - s.g->h1514 * R14.col(1);
  s.N = s.g->R4.transpose() * R14;
  s.cA = std::clamp(s.N(2, 2), -1.0, 1.0);
  s.sA = std::sqrt(1.0 - s.cA * s.cA);
  if (s.sA < kOrientationTolerance) throw OrientationSingular({chain + 1, "|sin A|", s.sA, -1});
  return s;
}

// Steps 3–5 for one σ_A and one U root; returns false if |c98| > 1 for this (b_A, b_U), storing
// c98 for the message. bE selects the elbow root.
bool solveCode(const ChainIkSetup& s, int code, Vector6d& q, double& c98Out) {
  using core::Rx;
  using core::Rz;
  const int bA = (code >> 2) & 1, bU = (code >> 1) & 1, bE = code & 1;
  const ChainGeometry& g = *s.g;
  const double sigma = bA ? -1.0 : 1.0;
  const double theta54 = std::atan2(sigma * s.N(0, 2), -sigma * s.N(1, 2));
  const double B = std::atan2(sigma * s.N(2, 0), sigma * s.N(2, 1));
  const double A = std::atan2(sigma * s.sA, s.cA);
  const Eigen::Matrix3d R5 = g.R4 * Rz(theta54);
  double sU = -R5.col(0).dot(s.o1413 - g.O4) / g.h1312;
  if (std::abs(sU) > 1.0 + kReachTolerance) throw UnreachableUPlane({s.chain + 1, "s_U", sU, code});
  sU = std::clamp(sU, -1.0, 1.0);
  const double theta1211 = bU ? M_PI - std::asin(sU) : std::asin(sU);
  const Eigen::Vector3d oU = s.o1413 - g.h1312 * (R5 * Rx(A) * Rz(theta1211)).col(1);
  const Eigen::Vector3d d = R5.transpose() * (oU - g.O4 - g.h65 * R5.col(1));
  double c98 = (d.y() * d.y() + d.z() * d.z() - g.h87 * g.h87 - g.h109 * g.h109) / (2.0 * g.h87 * g.h109);
  c98Out = c98;
  if (std::abs(c98) > 1.0 + kReachTolerance) return false;
  c98 = std::clamp(c98, -1.0, 1.0);
  const double theta98 = bE ? -std::acos(c98) : std::acos(c98);
  const double theta76 =
      std::atan2(d.z(), d.y()) - std::atan2(g.h109 * std::sin(theta98), g.h87 + g.h109 * std::cos(theta98));
  q << theta54, theta76, theta98, A - theta76 - theta98, theta1211, B - theta1211;
  for (int j = 0; j < kChainJoints; ++j) q[j] = wrapAngle(q[j]);
  return true;
}

}  // namespace

Eigen::Vector3d serialFactors(const Vector6d& q) {
  return {std::sin(q[2]), std::cos(q[4]), std::sin(q[1] + q[2] + q[3])};
}

int branchCode(const Vector6d& q) {
  const Eigen::Vector3d f = serialFactors(q);
  return 4 * (f[2] > 0.0 ? 0 : 1) + 2 * (f[1] > 0.0 ? 0 : 1) + (f[0] > 0.0 ? 0 : 1);
}

void requireSerialRegular(int chain, const Vector6d& q, int code) {
  static const char* names[3] = {"sin theta98", "cos theta1211", "sin A"};
  const Eigen::Vector3d f = serialFactors(q);
  for (int k = 0; k < 3; ++k)
    if (std::abs(f[k]) < kSerialTolerance) throw SerialSingular({chain + 1, names[k], f[k], code});
}

std::vector<ChainSolution> solveChainAll(const Model& model, int chain, const PlatformPose& pose) {
  const ChainIkSetup s = setup(model, chain, pose);
  std::vector<ChainSolution> solutions;
  for (int code = 0; code < 8; ++code) {
    Vector6d q;
    double c98;
    if (!solveCode(s, code, q, c98)) continue;
    const Eigen::Vector3d f = serialFactors(q);
    solutions.push_back({code, q, f.cwiseAbs().minCoeff() < kSerialTolerance});
  }
  return solutions;
}

Vector6d solveChain(const Model& model, int chain, const PlatformPose& pose, int code) {
  if (code < 0 || code > 7)
    throw core::InvalidInputError("rrrur3: chain " + std::to_string(chain + 1) + ": branch code " +
                                  std::to_string(code) + " is not in 0..7");
  const ChainIkSetup s = setup(model, chain, pose);
  Vector6d q;
  double c98;
  if (!solveCode(s, code, q, c98)) throw UnreachableReach({chain + 1, "c98", c98, code});
  return q;
}

JointVector inverseKinematics(const Model& model, const PlatformPose& pose, const BranchCodes& codes) {
  JointVector q;
  for (int i = 0; i < kChains; ++i) q.segment<6>(6 * i) = solveChain(model, i, pose, codes[i]);
  return q;
}

namespace {

Eigen::PartialPivLU<Matrix6d> factorJacobian(const Model& model, int i, const Vector6d& qi, ChainFrames& frames) {
  requireSerialRegular(i, qi, branchCode(qi));
  frames = chainFrames(model.chain[i], qi);
  return Eigen::PartialPivLU<Matrix6d>(chainJacobian(frames));
}

}  // namespace

JointVector velocityIk(const Model& model, const JointVector& q, const Vector6d& twist) {
  if (!q.allFinite() || !twist.allFinite()) throw core::InvalidInputError("rrrur3 velocity IK: non-finite input");
  JointVector qd;
  ChainFrames frames;
  for (int i = 0; i < kChains; ++i)
    qd.segment<6>(6 * i) = factorJacobian(model, i, q.segment<6>(6 * i), frames).solve(twist);
  return qd;
}

JointVector accelerationIk(const Model& model, const JointVector& q, const JointVector& qd,
                           const Vector6d& platformAcceleration) {
  if (!qd.allFinite() || !platformAcceleration.allFinite())
    throw core::InvalidInputError("rrrur3 acceleration IK: non-finite input");
  JointVector qdd;
  ChainFrames frames;
  for (int i = 0; i < kChains; ++i) {
    const auto lu = factorJacobian(model, i, q.segment<6>(6 * i), frames);
    qdd.segment<6>(6 * i) = lu.solve(platformAcceleration - chainBiasAcceleration(frames, qd.segment<6>(6 * i)));
  }
  return qdd;
}

JointVector BranchTracker::track(const Model& model, const PlatformPose& pose) {
  JointVector q;
  for (int i = 0; i < kChains; ++i) q.segment<6>(6 * i) = trackChain(model, i, pose);
  return q;
}

Vector6d BranchTracker::trackChain(const Model& model, int i, const PlatformPose& pose) {
  auto previous = previous_.segment<6>(6 * i);
  if (!started_[i]) {
    previous = solveChain(model, i, pose, codes_[i]);
    started_[i] = true;
    return previous;
  }
  const std::vector<ChainSolution> all = solveChainAll(model, i, pose);
  if (all.empty()) throw UnreachableReach({i + 1, "c98 (every code)", NAN, codes_[i]});
  double best = INFINITY;
  const ChainSolution* nearest = nullptr;
  for (const ChainSolution& s : all) {
    double distance = 0.0;
    for (int j = 0; j < kChainJoints; ++j) distance = std::max(distance, std::abs(wrapAngle(s.q[j] - previous[j])));
    if (distance < best) best = distance, nearest = &s;
  }
  if (nearest->code != codes_[i]) throw BranchSwitch(i + 1, codes_[i], nearest->code);
  previous = nearest->q;
  return previous;
}

}  // namespace mechsim::rrrur3
