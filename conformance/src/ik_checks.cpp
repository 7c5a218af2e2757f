// ik.closure, ik.velocity, ik.acceleration, ik.unreachable.
#include "mechanism_support.hpp"
#include "mechsim/conformance/isolation.hpp"
#include "mechsim/conformance/mechanism_checks.hpp"
#include "text.hpp"

namespace mechsim::conformance {

namespace {

// FK(IK(x)) reproduces x to ~1e-14 for closed-form IK; 1e-9 leaves room for an iterative IK
// converged to 1e-10 while still catching any wrong branch or formula.
constexpr double kClosureTolerance = 1e-9;
// Richardson-extrapolated central differences: truncation O(h⁴) ≈ 1e-12, round-off ≈ ε|q|/h ≈ 1e-13
// for exact IK positions; 1e-6 also allows IK positions converged to ~1e-10.
constexpr double kVelocityTolerance = 1e-6;
// Second differences amplify round-off by 1/h² (≈ 4e6 for h = 1e-3/2): ≈ 1e-9 for exact positions,
// so 1e-5 still allows IK positions converged to ~1e-12.
constexpr double kAccelerationTolerance = 1e-5;

// Compares the rates the IK returned with the finite-difference estimates, coordinate by coordinate.
std::string compareRates(const MechanismDescription& d, const std::string& what, const Eigen::VectorXd& ik,
                         const Eigen::VectorXd& fd, double tolerance) {
  const auto pairs = rateCoordinates(d);
  Eigen::VectorXd a(static_cast<Eigen::Index>(pairs.size())), b(a.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    a[static_cast<Eigen::Index>(k)] = ik[pairs[k].second];
    b[static_cast<Eigen::Index>(k)] = fd[pairs[k].first];
  }
  const double err = relativeError(a, b);
  if (err <= tolerance) return {};
  Eigen::Index worst = 0;
  (a - b).cwiseAbs().maxCoeff(&worst);
  const int j = pairs[static_cast<std::size_t>(worst)].second;
  return what + " of '" + d.velocityCoordinates[static_cast<std::size_t>(j)].name + "' is " + str(a[worst]) +
         " but finite differences of IK positions give " + str(b[worst]) + " (relative error " + str(err) + " > " +
         str(tolerance) + ")";
}

template <class PerSample>
Finding forAcceptedSamples(const MechanismFactory& make, const std::string& summary, PerSample&& perSample) {
  auto m = make();
  const auto samples = m->samples();
  std::vector<std::string> problems;
  for (int i = 0; i < acceptedCount(*m); ++i) {
    progress(describeSample(m->description(), samples, i));
    if (auto e = perSample(*m, samples[static_cast<std::size_t>(i)]); !e.empty())
      problems.push_back(describeSample(m->description(), samples, i) + ": " + e);
  }
  if (!problems.empty()) return failed(joinProblems(problems));
  return passed(std::to_string(acceptedCount(*m)) + " samples: " + summary);
}

}  // namespace

Finding checkIkClosure(const MechanismFactory& make) {
  return forAcceptedSamples(make, "FK(IK(x)) = x within " + str(kClosureTolerance) + ", constraints closed",
                            [](Mechanism& m, const TaskState& s) -> std::string {
    JointState j;
    if (auto e = outcomeError("inverseKinematics", m.inverseKinematics(s, {}, j)); !e.empty()) return e;
    const auto& d = m.description();
    if (j.q.size() != static_cast<Eigen::Index>(d.positionCoordinates.size()) ||
        j.v.size() != static_cast<Eigen::Index>(d.velocityCoordinates.size()) || j.a.size() != j.v.size())
      return "inverseKinematics returned q, v, a of sizes " + str(j.q.size()) + ", " + str(j.v.size()) + ", " +
             str(j.a.size());
    if (!j.q.allFinite() || !j.v.allFinite() || !j.a.allFinite()) return "inverseKinematics returned non-finite values";
    TaskState x;
    if (auto e = outcomeError("forwardKinematics", m.forwardKinematics(j, x)); !e.empty()) return e;
    if (x.position.size() != s.position.size()) return "forwardKinematics returned " + str(x.position.size()) + " task coordinates";
    if (double err = relativeError(x.position, s.position); err > kClosureTolerance)
      return "forwardKinematics(inverseKinematics(x)) differs from x by " + str(err) + " (relative) > " +
             str(kClosureTolerance);
    const DaeModel* dae = m.dae();
    if (dae == nullptr) return "dae() returned no DAE model";
    // Velocities zeroed: this measures position closure only (ik.velocity judges the rates).
    const JointState still{j.q, Eigen::VectorXd::Zero(j.v.size()), Eigen::VectorXd::Zero(j.v.size())};
    Eigen::VectorXd u, y, yp;
    if (auto e = daeInputs(*dae, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(d.efforts.size())),
                           Eigen::VectorXd::Zero(static_cast<Eigen::Index>(d.externalLoads.size())), u);
        !e.empty())
      return e;
    if (auto e = outcomeError("dae()->consistentInitialValues", dae->consistentInitialValues(still, u, y, yp)); !e.empty())
      return e;
    const double residual = dae->constraintResidual(y);
    if (!(residual <= kClosureTolerance * std::max(1.0, j.q.cwiseAbs().maxCoeff())))
      return "the IK positions leave a constraint residual of " + str(residual) + " > " + str(kClosureTolerance);
    return {};
  });
}

Finding checkIkVelocity(const MechanismFactory& make) {
  return forAcceptedSamples(make, "IK velocities match finite differences within " + str(kVelocityTolerance),
                            [](Mechanism& m, const TaskState& s) -> std::string {
    JointState j;
    if (auto e = outcomeError("inverseKinematics", m.inverseKinematics(s, {}, j)); !e.empty()) return e;
    PathDerivatives fd;
    if (auto e = pathDerivatives(m, s, fd); !e.empty()) return e;
    return compareRates(m.description(), "the IK velocity", j.v, fd.qdot, kVelocityTolerance);
  });
}

Finding checkIkAcceleration(const MechanismFactory& make) {
  return forAcceptedSamples(make, "IK accelerations match second differences within " + str(kAccelerationTolerance),
                            [](Mechanism& m, const TaskState& s) -> std::string {
    JointState j;
    if (auto e = outcomeError("inverseKinematics", m.inverseKinematics(s, {}, j)); !e.empty()) return e;
    PathDerivatives fd;
    if (auto e = pathDerivatives(m, s, fd); !e.empty()) return e;
    return compareRates(m.description(), "the IK acceleration", j.a, fd.qddot, kAccelerationTolerance);
  });
}

Finding checkIkUnreachable(const MechanismFactory& make) {
  auto m = make();
  const auto samples = m->samples();
  std::vector<std::string> problems;
  for (int i = acceptedCount(*m); i < static_cast<int>(samples.size()); ++i) {
    progress("inverseKinematics at unreachable " + describeSample(m->description(), samples, i));
    JointState j;
    const Outcome o = m->inverseKinematics(samples[static_cast<std::size_t>(i)], {}, j);
    const std::string where = describeSample(m->description(), samples, i);
    if (o) problems.push_back(where + " must be unreachable but inverseKinematics returned " + toString(o.status));
    else if (o.message.empty()) problems.push_back(where + " was refused without a message");
  }
  if (!problems.empty()) return failed(joinProblems(problems));
  return passed(std::to_string(m->rejectedSamples()) + " unreachable samples refused with a message");
}

}  // namespace mechsim::conformance
