#include "mechsim/rrrur3/forward_dynamics.hpp"

#include <sstream>

#include "mechsim/rrrur3/errors.hpp"
#include "mechsim/rrrur3/reduced_statics.hpp"

namespace mechsim::rrrur3 {

ClosedLoopSystem::ClosedLoopSystem(const Model& model, const PlatformShares& shares)
    : model_(model), chains_(model, shares) {}

const std::array<ChainFrames, kChains>& ClosedLoopSystem::framesAt(core::ConstVectorRef q) const {
  if (!(q.size() == cachedQ_.size() && q == cachedQ_)) {  // IDA evaluates the same q several times
    if (!q.allFinite()) throw core::RecoverableResidualError("rrrur3 DAE: non-finite joint coordinates");
    cachedQ_ = q;
    cachedFrames_ = allFrames(model_, cachedQ_);
  }
  return cachedFrames_;
}

void ClosedLoopSystem::positionRate(core::ConstVectorRef, core::ConstVectorRef v, core::VectorRef qdot) const {
  qdot = v;
}

void ClosedLoopSystem::constraints(core::ConstVectorRef q, core::VectorRef phi) const { phi = closureResidual(framesAt(q)); }

void ClosedLoopSystem::constraintJacobians(core::ConstVectorRef q, Eigen::MatrixXd& phiQ, Eigen::MatrixXd& J) const {
  J = closureJacobian(framesAt(q));  // G = ∂Φ/∂q on Φ = 0 and q̇ = v, so both are G
  phiQ = J;
}

void ClosedLoopSystem::motionResidual(double, core::ConstVectorRef q, core::ConstVectorRef v, core::ConstVectorRef vdot,
                                      core::ConstVectorRef u, core::VectorRef r) const {
  const auto& frames = framesAt(q);
  const JointVector qj = q, vj = v, aj = vdot;
  r = openChainInverseDynamics(chains_, frames, qj, vj, aj, fe_);
  for (int i = 0; i < kChains; ++i) {
    r[6 * i + 1] -= u[2 * i];
    r[6 * i + 2] -= u[2 * i + 1];
  }
}

void ClosedLoopSystem::inputForces(double, core::ConstVectorRef, core::ConstVectorRef, core::ConstVectorRef u,
                                   core::VectorRef Bu) const {
  Bu.setZero();
  for (int i = 0; i < kChains; ++i) {  // τ76 and τ98 drive the second and third joint of each chain
    Bu[6 * i + 1] = u[2 * i];
    Bu[6 * i + 2] = u[2 * i + 1];
  }
}

void ClosedLoopSystem::massMatrix(core::ConstVectorRef q, Eigen::MatrixXd& M) const {
  M = Eigen::MatrixXd::Zero(18, 18);
  for (int i = 0; i < kChains; ++i) M.block<6, 6>(6 * i, 6 * i) = chains_.massMatrix(i, q.segment<6>(6 * i));
}

void ClosedLoopSystem::jacobianRateTimesVelocity(core::ConstVectorRef q, core::ConstVectorRef v,
                                                 core::VectorRef jdotV) const {
  jdotV = closureBias(framesAt(q), v);
}

double ClosedLoopSystem::energy(core::ConstVectorRef q, core::ConstVectorRef v) const {
  double e = 0.0;
  for (int i = 0; i < kChains; ++i) e += chains_.energy(i, q.segment<6>(6 * i), v.segment<6>(6 * i));
  return e;
}

PlatformPose ClosedLoopSystem::platformPose(core::ConstVectorRef q) const {
  const ChainFrames& f = framesAt(q)[0];
  return {f.P, f.R17};
}

JointVector forwardAccelerations(const Model& model, const ClosedLoopSystem& system, const JointVector& q,
                                 const JointVector& qd, const Vector6d& tau, ClosureVector* lambda) {
  if (!q.allFinite() || !qd.allFinite() || !tau.allFinite())
    throw core::InvalidInputError("rrrur3 forward dynamics: non-finite joint state or torques");
  ReducedMatrix A;
  reducedMatrix(allFrames(model, q), A);
  if (const double rc = Eigen::PartialPivLU<ReducedMatrix>(A).rcond(); !(rc >= kParallelRcond))
    throw ParallelSingular("forward dynamics", rc);
  Eigen::VectorXd qdd, l;
  core::GglDae(system).accelerations(0.0, q, qd, tau, qdd, l);
  if (lambda) *lambda = l;
  return qdd;
}

Plant::Plant(const Model& model, PlantOptions options, const PlatformShares& shares)
    : model_(model), options_(options), system_(model, shares), dae_(system_) {}

Plant::~Plant() = default;

namespace {

// |F|inf allowed at a (re)start: an IK start is consistent to round-off; a state the integrator
// reached (restore, requestRestart) carries its constraint drift, a few times its tolerances.
constexpr double kStartResidualLimit = 1e-10, kRestartResidualLimit = 1e-7;

}  // namespace

void Plant::initialize(double t0, const JointVector& q, const JointVector& v, const Vector6d& fe) {
  system_.setExternalLoad(fe);
  restore(t0, q, v);
  residualLimit_ = kStartResidualLimit;
}

void Plant::restore(double t, const JointVector& q, const JointVector& v) {
  if (!std::isfinite(t) || !q.allFinite() || !v.allFinite())
    throw core::InvalidInputError("rrrur3 plant: non-finite initial time or joint state");
  t_ = t;
  q_ = q;
  v_ = v;
  running_ = false;
  residualLimit_ = kRestartResidualLimit;
}

void Plant::restart(const Vector6d& tau) {
  tau_ = tau;
  Eigen::VectorXd y, yp, r(dae_.size());
  dae_.consistentValues(t_, q_, v_, tau_, y, yp);
  dae_.residual(t_, y, yp, tau_, r);
  initialResidual_ = r.cwiseAbs().maxCoeff();
  if (!(initialResidual_ <= residualLimit_)) {
    std::ostringstream os;
    os << "rrrur3 plant: inconsistent initial state at t = " << t_ << " s (|F|inf = " << initialResidual_
       << " > " << residualLimit_ << "); start from an IK solution";
    throw core::ModelError(os.str());
  }
  if (!integrator_) {
    core::DaeOptions o;
    o.relativeTolerance = options_.relativeTolerance;
    o.absoluteTolerances = Eigen::VectorXd::Constant(dae_.size(), options_.multiplierTolerance);
    o.absoluteTolerances.head(18).setConstant(options_.positionTolerance);
    o.absoluteTolerances.segment(18, 18).setConstant(options_.velocityTolerance);
    o.absoluteTolerances.tail(kConstraints).setConstant(options_.driftMultiplierTolerance);
    o.maxStepSize = options_.maxStepSize;
    o.initialStepSize = options_.initialStepSize;
    o.jacobianReuseCjChange = options_.jacobianReuseCjChange;
    o.newtonConvergenceCoefficient = options_.newtonConvergenceCoefficient;
    o.residualsPerJacobian = dae_.jacobianResidualEvaluations();
    integrator_ = std::make_unique<core::DaeIntegrator>(
        dae_.size(), [this](double t, core::ConstVectorRef yy, core::ConstVectorRef yyp, core::VectorRef rr) {
          dae_.residual(t, yy, yyp, tau_, rr);
        },
        dae_.differentialIds(), o,
        [this](double t, double cj, core::ConstVectorRef yy, core::ConstVectorRef yyp, Eigen::MatrixXd& J) {
          dae_.jacobian(t, cj, yy, yyp, tau_, J);  // exact multiplier columns: 37 residuals, not 61
        });
  }
  integrator_->reinitialize(t_, y, yp);
  running_ = true;
  residualLimit_ = kRestartResidualLimit;
}

void Plant::step(double h, const Vector6d& tau) {
  if (!(h > 0.0) || !tau.allFinite()) throw core::InvalidInputError("rrrur3 plant: need h > 0 and finite torques");
  const double t = t_ + h;
  if (!running_ || (tau != tau_ && options_.restartOnInputChange)) {
    restart(tau);
  } else if (tau != tau_) {
    dae_.continueAcrossInputJump(*integrator_, tau_, tau);  // IDA continues across the jump of q̈ and λ
  }
  tau_ = tau;  // read by the residual
  integrator_->advanceTo(t);
  t_ = integrator_->time();
  q_ = integrator_->y().head<18>();
  v_ = integrator_->y().segment<18>(18);
}

void Plant::advanceTo(double t, const Vector6d& tau) {
  if (!running_ || tau != tau_) restart(tau);
  integrator_->advanceTo(t);
  t_ = integrator_->time();
  q_ = integrator_->y().head<18>();
  v_ = integrator_->y().segment<18>(18);
}

double Plant::constraintResidual() const {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(dae_.size());
  y.head<18>() = q_;
  y.segment<18>(18) = v_;
  return dae_.constraintResidual(y);
}

double Plant::energy() const { return system_.energy(q_, v_); }

}  // namespace mechsim::rrrur3
