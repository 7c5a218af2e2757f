// dynamics.inverse_forward, dynamics.virtual_power, dynamics.constraint_drift.
#include <cmath>

#include "mechanism_support.hpp"
#include "mechsim/conformance/isolation.hpp"
#include "mechsim/conformance/mechanism_checks.hpp"
#include "mechsim/core/dae_integrator.hpp"
#include "text.hpp"

namespace mechsim::conformance {

namespace {

// Inverse and forward dynamics solve the same equations of motion; a round trip loses only the
// conditioning of those solves (~1e3 · ε) and J̇v by finite differences (~1e-10 relative).
constexpr double kRoundTripTolerance = 1e-7;
// dE/dt by Richardson central differences of the DAE energy along y' (truncation ~1e-12, round-off
// ~ε|E|/h) against the effort power; 1e-6 of the power scale.
constexpr double kPowerTolerance = 1e-6;
// IDA at rtol 1e-8 keeps the GGL constraints to its Newton tolerance, far below this.
constexpr double kDriftTolerance = 1e-7;
constexpr double kDriftDuration = 0.1;  // s
constexpr int kDriftSteps = 10;

Eigen::VectorXd zeros(std::size_t n) { return Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n)); }

// The efforts that drive the sample's IK motion: a realistic input for the checks below. Only their
// values are used, so a wrong inverse dynamics does not spoil those checks.
std::string sampleEfforts(Mechanism& m, const JointState& j, const Eigen::VectorXd& loads, Eigen::VectorXd& tau) {
  Efforts e;
  if (auto err = outcomeError("inverseDynamics", m.inverseDynamics(j, loads, e)); !err.empty()) return err;
  if (e.actuated.size() != static_cast<Eigen::Index>(m.description().efforts.size()))
    return "inverseDynamics returned " + str(e.actuated.size()) + " efforts, the description lists " +
           str(m.description().efforts.size());
  tau = e.actuated;
  return {};
}

template <class PerSample>
Finding forAcceptedSamples(const MechanismFactory& make, const std::string& summary, PerSample&& perSample) {
  auto m = make();
  const auto samples = m->samples();
  std::vector<std::string> problems;
  for (int i = 0; i < acceptedCount(*m); ++i) {
    const std::string where = describeSample(m->description(), samples, i);
    progress(where);
    JointState j;
    std::string e = dynamicsState(*m, samples[static_cast<std::size_t>(i)], j);
    if (e.empty()) e = perSample(*m, j);
    if (!e.empty()) problems.push_back(where + ": " + e);
  }
  if (!problems.empty()) return failed(joinProblems(problems));
  return passed(std::to_string(acceptedCount(*m)) + " samples: " + summary);
}

}  // namespace

Finding checkInverseForward(const MechanismFactory& make) {
  return forAcceptedSamples(make, "inverse and forward dynamics agree within " + str(kRoundTripTolerance),
                            [](Mechanism& m, const JointState& j) -> std::string {
    const auto& d = m.description();
    const Eigen::VectorXd loads = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(d.externalLoads.size()));
    Eigen::VectorXd tau, aForward, tauBack, aBack;
    if (auto e = sampleEfforts(m, j, loads, tau); !e.empty()) return e;
    if (auto e = outcomeError("forwardDynamics", m.forwardDynamics(j, tau, loads, aForward)); !e.empty()) return e;
    if (aForward.size() != j.v.size()) return "forwardDynamics returned " + str(aForward.size()) + " accelerations";
    JointState commanded = j;
    commanded.a = aForward;
    if (auto e = sampleEfforts(m, commanded, loads, tauBack); !e.empty()) return e;
    if (double err = relativeError(tauBack, tau); !(err <= kRoundTripTolerance))
      return "inverseDynamics of the accelerations forwardDynamics gives under efforts τ returns efforts that differ "
             "from τ by " + str(err) + " (relative) > " + str(kRoundTripTolerance) + " (τ = " + str(tau.transpose()) +
             ", back: " + str(tauBack.transpose()) + ")";
    if (auto e = outcomeError("forwardDynamics", m.forwardDynamics(j, tauBack, loads, aBack)); !e.empty()) return e;
    if (double err = relativeError(aBack, aForward); !(err <= kRoundTripTolerance))
      return "forwardDynamics under the inverse-dynamics efforts misses the commanded accelerations by " + str(err) +
             " (relative) > " + str(kRoundTripTolerance);
    return {};
  });
}

Finding checkVirtualPower(const MechanismFactory& make) {
  return forAcceptedSamples(make, "effort power = dE/dt within " + str(kPowerTolerance) + " (zero external loads)",
                            [](Mechanism& m, const JointState& j) -> std::string {
    const auto& d = m.description();
    const DaeModel* dae = m.dae();
    if (dae == nullptr) return "dae() returned no DAE model";
    const Eigen::VectorXd loads = zeros(d.externalLoads.size());
    Eigen::VectorXd tau, u, y, yp;
    if (auto e = sampleEfforts(m, j, loads, tau); !e.empty()) return e;
    if (auto e = daeInputs(*dae, tau, loads, u); !e.empty()) return e;
    if (auto e = outcomeError("dae()->consistentInitialValues", dae->consistentInitialValues(j, u, y, yp)); !e.empty())
      return e;
    // Power of the efforts on their actuated coordinates (efforts[k] ↔ k-th actuated velocity).
    double power = 0.0, powerScale = 0.0;
    for (std::size_t i = 0, k = 0; i < d.velocityCoordinates.size(); ++i)
      if (d.velocityCoordinates[i].actuated && k < d.efforts.size()) {
        const double p = tau[static_cast<Eigen::Index>(k++)] * j.v[static_cast<Eigen::Index>(i)];
        power += p;
        powerScale += std::abs(p);
      }
    const double h = 1e-4 / std::max(1.0, yp.cwiseAbs().maxCoeff());
    auto energyAt = [&](double t) { return dae->energy(y + t * yp); };
    const double d1 = (energyAt(h) - energyAt(-h)) / (2 * h), d2 = (energyAt(h / 2) - energyAt(-h / 2)) / h;
    const double dEdt = (4 * d2 - d1) / 3;
    const double E = dae->energy(y);
    const double tolerance = kPowerTolerance * (powerScale + std::abs(dEdt)) + 1e-12 * std::abs(E) / h;
    if (!(std::abs(dEdt - power) <= tolerance))
      return "dE/dt = " + str(dEdt) + " W but the efforts deliver " + str(power) + " W (difference " +
             str(dEdt - power) + " > " + str(tolerance) + ")";
    return {};
  });
}

Finding checkConstraintDrift(const MechanismFactory& make) {
  return forAcceptedSamples(make, str(kDriftDuration) + " s forward runs keep the constraints within " + str(kDriftTolerance),
                            [](Mechanism& m, const JointState& j) -> std::string {
    const auto& d = m.description();
    const DaeModel* dae = m.dae();
    if (dae == nullptr) return "dae() returned no DAE model";
    const Eigen::VectorXd loads = zeros(d.externalLoads.size());
    Eigen::VectorXd tau, u, y, yp;
    if (auto e = sampleEfforts(m, j, loads, tau); !e.empty()) return e;
    if (auto e = daeInputs(*dae, tau, loads, u); !e.empty()) return e;
    if (auto e = outcomeError("dae()->consistentInitialValues", dae->consistentInitialValues(j, u, y, yp)); !e.empty())
      return e;
    const double scale = std::max(1.0, y.head(static_cast<Eigen::Index>(d.positionCoordinates.size())).cwiseAbs().maxCoeff());
    if (double r = dae->constraintResidual(y); !(r <= kDriftTolerance * scale))
      return "the initial values leave a constraint residual of " + str(r);
    auto residual = [dae, &u](double t, core::ConstVectorRef yy, core::ConstVectorRef yyp, core::VectorRef r) {
      Eigen::VectorXd out(r.size());
      const Outcome o = dae->residual(t, yy, yyp, u, out);
      if (!o) throw core::ModelError("dae()->residual: " + o.message);
      r = out;
    };
    try {
      core::DaeOptions options;
      // IDA's own first-step estimate can be ~1e-11 s, where an index-2 Newton matrix is singular.
      options.initialStepSize = 1e-3 * kDriftDuration / kDriftSteps;
      core::DaeIntegrator ida(dae->size(), residual, dae->differentialIds(), options);
      ida.reinitialize(0.0, y, yp);
      for (int k = 1; k <= kDriftSteps; ++k) {
        const double t = kDriftDuration * k / kDriftSteps;
        ida.advanceTo(t);
        const double r = dae->constraintResidual(ida.y());
        if (!(r <= kDriftTolerance * scale))
          return "the constraint residual reached " + str(r) + " at t = " + str(t) + " s (> " +
                 str(kDriftTolerance * scale) + ")";
      }
    } catch (const std::exception& e) {
      return std::string("the forward run failed: ") + e.what();
    }
    return {};
  });
}

}  // namespace mechsim::conformance
