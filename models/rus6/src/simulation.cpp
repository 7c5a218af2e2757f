#include "mechsim/rus6/simulation.hpp"

#include <cmath>
#include <sstream>

#include "mechsim/core/constraint_projection.hpp"

namespace mechsim::rus6 {

namespace {

using System = ForwardDynamicsSystem;
constexpr int nq = System::kPositions, nv = System::kVelocities, nc = System::kConstraints;
constexpr double kInitialResidualLimit = 1e-10;  // rus6.md §7.5 step 4

}  // namespace

ForwardSimulation::ForwardSimulation(const Model& model, ToolLoad load, TorqueFunction torque, SimulationOptions o)
    : system_(model, load), dae_(system_), torque_(std::move(torque)) {
  core::DaeOptions options;
  options.relativeTolerance = o.relativeTolerance;
  options.absoluteTolerances.resize(kSize);
  options.absoluteTolerances << Eigen::VectorXd::Constant(nq, o.positionTolerance),
      Eigen::VectorXd::Constant(nv, o.velocityTolerance), Eigen::VectorXd::Constant(nc, o.forceMultiplierTolerance),
      Eigen::VectorXd::Constant(nc, o.driftMultiplierTolerance), o.positionTolerance;
  options.maxStepSize = o.maxStepSize;
  options.initialStepSize = o.initialStepSize;
  options.jacobianReuseCjChange = o.jacobianReuseCjChange;
  Eigen::VectorXd ids(kSize);
  ids << dae_.differentialIds(), 1.0;
  core::DaeJacobianFunction jacobian;
  if (!o.torqueDependsOnState) {
    jacobian = [this](double t, double cj, core::ConstVectorRef y, core::ConstVectorRef yp, Eigen::MatrixXd& J) {
      this->jacobian(t, cj, y, yp, J);
    };
    options.residualsPerJacobian = kJacobianResidualEvaluations;
  }
  integrator_ = std::make_unique<core::DaeIntegrator>(
      kSize, [this](double t, core::ConstVectorRef y, core::ConstVectorRef yp, core::VectorRef r) { residual(t, y, yp, r); },
      ids, options, jacobian);
  r0_.resize(kSize);
  r1_.resize(kSize);
}

ForwardSimulation::~ForwardSimulation() = default;

void ForwardSimulation::residual(double t, core::ConstVectorRef y, core::ConstVectorRef yp, core::VectorRef r) const {
  const Vector6d u = torque_(t, y.head(nq), y.segment(nq, nv));
  dae_.residual(t, y.head(kDaeSize), yp.head(kDaeSize), u, r.head(kDaeSize));
  r[kWork] = yp[kWork] - system_.inputPower(y.head(nq), y.segment(nq, nv), u);
}

void ForwardSimulation::jacobian(double t, double cj, core::ConstVectorRef y, core::ConstVectorRef yp,
                                 Eigen::MatrixXd& J) const {
  constexpr int v0 = nq, l0 = nq + nv, m0 = nq + nv + nc;
  J.setZero(kSize, kSize);
  residual(t, y, yp, r0_);
  yPerturbed_ = y;
  ypPerturbed_ = yp;
  const double root = 1.4901161193847656e-08;  // √ε
  // Perturbs columns `cols` together; `rows(col)` lists the rows each may reach.
  auto differences = [&](const int* cols, int count, bool perLeg) {
    double delta[kLegs];
    for (int k = 0; k < count; ++k) {
      const int j = cols[k];
      delta[k] = root * std::max(1.0, std::abs(y[j]));
      yPerturbed_[j] += delta[k];
      ypPerturbed_[j] += cj * delta[k];
    }
    residual(t, yPerturbed_, ypPerturbed_, r1_);
    for (int k = 0; k < count; ++k) {
      const int j = cols[k];
      if (perLeg) {  // leg k's rows: q̇, motion, Φ and Φ_v v blocks
        for (int block : {0, v0, l0, m0}) J.block<3, 1>(block + 3 * k, j) = (r1_.segment<3>(block + 3 * k) - r0_.segment<3>(block + 3 * k)) / delta[k];
      } else {
        J.col(j) = (r1_ - r0_) / delta[k];
      }
      yPerturbed_[j] = y[j];
      ypPerturbed_[j] = yp[j];
    }
  };
  int cols[kLegs];
  for (int offset : {0, v0})
    for (int c = 0; c < 3; ++c) {
      for (int i = 0; i < kLegs; ++i) cols[i] = offset + 3 * i + c;
      differences(cols, kLegs, true);
    }
  for (int j = System::kPlatform; j < nq; ++j) differences(&j, 1, false);
  for (int j = v0 + System::kPlatform; j < v0 + nv; ++j) differences(&j, 1, false);
  // Linear parts: F_v ∋ −Jᵀλ, F_q ∋ Φ_qᵀμ, F_W = Ẇ − Σ t θ̇5 − tool power.
  system_.constraintJacobians(y.head(nq), phiQ_, Jv_);
  J.block(v0, l0, nv, nc) = -Jv_.transpose();
  J.block(0, m0, nq, nc) = phiQ_.transpose();
  J(kWork, kWork) = cj;
  const Vector6d u = torque_(t, y.head(nq), y.segment(nq, nv));
  for (int i = 0; i < kLegs; ++i) {
    J(kWork, v0 + 3 * i) = -u[i];
    J(kWork, v0 + 3 * i + 1) = J(kWork, v0 + 3 * i + 2) = 0.0;
  }
}

void ForwardSimulation::consistentStart(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double work) {
  Eigen::VectorXd y0, yp0, y(kSize), yp(kSize);
  const Vector6d u = torque_(t, q, v);
  dae_.consistentValues(t, q, v, u, y0, yp0);
  y << y0, work;
  yp << yp0, system_.inputPower(q, v, u);
  integrator_->reinitialize(t, y, yp);
  const double r = residualNorm();
  if (!(r <= kInitialResidualLimit)) {
    std::ostringstream os;
    os << "rus6 forward dynamics: initial values are not consistent at t = " << t << " s (residual " << r
       << " > " << kInitialResidualLimit << ")";
    throw core::ModelError(os.str());
  }
}

void ForwardSimulation::start(double t0, const IkSolution& ik) {
  if (ik.level < IkLevel::velocity)
    throw core::InvalidInputError("rus6 forward dynamics: the start needs IK solved to the velocity level");
  Eigen::VectorXd q, v, vdot;
  System::pack(ik, q, v, vdot);
  consistentStart(t0, q, v, 0.0);
}

void ForwardSimulation::restart(double t, const Eigen::VectorXd& y) {
  Eigen::VectorXd q = y.head(nq), v = y.segment(nq, nv);
  // An integrated state has drifted off Φ = 0 and J v = 0 (up to 1e-9 m, rus6.md §7.5), more than
  // the start's residual limit allows.
  core::projectOntoConstraints(system_, q, v);
  q.segment<4>(System::kQuaternion).normalize();  // projection onto the unit quaternions
  consistentStart(t, q, v, y[kWork]);
}

void ForwardSimulation::continueAcrossTorqueJump(const Vector6d& before, const Vector6d& after) {
  const Eigen::VectorXd& x = y();
  const auto q = x.head(nq), v = x.segment(nq, nv);
  Eigen::VectorXd daeValue, daeRate, daeCurvature;
  dae_.inputJump(time(), q, v, before, after, daeValue, daeRate, daeCurvature);
  Eigen::VectorXd value = Eigen::VectorXd::Zero(kSize), rate = value, curvature = value;
  value.head(kDaeSize) = daeValue;
  rate.head(kDaeSize) = daeRate;
  curvature.head(kDaeSize) = daeCurvature;
  // Ẇ = P(q, v, u) jumps with u; Ẅ = P_q q̇ + P_v v̇ jumps by P(q, v̇⁺, u⁺) − P(q, v̇⁻, u⁻), since P is
  // linear in v and its q-derivative does not involve u.
  const Eigen::VectorXd vdotBefore = yp().segment(nq, nv), vdotAfter = vdotBefore + daeRate.segment(nq, nv);
  rate[kWork] = system_.inputPower(q, v, after) - system_.inputPower(q, v, before);
  curvature[kWork] = system_.inputPower(q, vdotAfter, after) - system_.inputPower(q, vdotBefore, before);
  integrator_->continueAcrossJump(value, rate, curvature);
}

void ForwardSimulation::advanceTo(double t) { integrator_->advanceTo(t); }
void ForwardSimulation::advanceTo(double t, double horizon) { integrator_->advanceTo(t, horizon); }
double ForwardSimulation::time() const noexcept { return integrator_->time(); }
const Eigen::VectorXd& ForwardSimulation::y() const noexcept { return integrator_->y(); }
const Eigen::VectorXd& ForwardSimulation::yp() const noexcept { return integrator_->yp(); }
core::DaeStatistics ForwardSimulation::statistics() const { return integrator_->statistics(); }

double ForwardSimulation::residualNorm() const {
  Eigen::VectorXd r(kSize);
  residual(time(), y(), yp(), r);
  return r.cwiseAbs().maxCoeff();
}

Monitor ForwardSimulation::monitor() const {
  const Eigen::VectorXd& x = y();
  const auto q = x.head(nq), v = x.segment(nq, nv);
  Monitor m;
  Eigen::VectorXd phi(nc);
  system_.constraints(q, phi);
  m.positionResidual = phi.cwiseAbs().maxCoeff();
  m.normResidual = std::abs(q.segment<4>(System::kQuaternion).norm() - 1.0);
  Eigen::MatrixXd phiQ, J;
  system_.constraintJacobians(q, phiQ, J);
  m.velocityResidual = (J * v).cwiseAbs().maxCoeff();
  m.multiplierNorm = dae_.convergedDriftMultiplier(x.head(kDaeSize), yp().head(kDaeSize)).cwiseAbs().maxCoeff();
  m.energy = system_.energy(q, v);
  m.work = x[kWork];
  return m;
}

IkSolution ForwardSimulation::state() const {
  IkSolution s;
  system_.unpack(y().head(nq), y().segment(nq, nv), yp().segment(nq, nv), s);
  return s;
}

}  // namespace mechsim::rus6
