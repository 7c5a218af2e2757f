#include "mechsim/core/ggl_dae.hpp"

#include <algorithm>
#include <cmath>

#include "mechsim/core/argument_checks.hpp"

namespace mechsim::core {

void ConstrainedSystem::massMatrix(ConstVectorRef q, Eigen::MatrixXd& M) const {
  const int nv = velocitySize();
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(nv), u = Eigen::VectorXd::Zero(inputSize());
  Eigen::VectorXd a = Eigen::VectorXd::Zero(nv), bias(nv), column(nv);
  motionResidual(0.0, q, v, a, u, bias);  // gravity only
  M.resize(nv, nv);
  for (int j = 0; j < nv; ++j) {
    a[j] = 1.0;
    motionResidual(0.0, q, v, a, u, column);
    M.col(j) = column - bias;
    a[j] = 0.0;
  }
}

void ConstrainedSystem::inputForces(double t, ConstVectorRef q, ConstVectorRef v, ConstVectorRef u, VectorRef Bu) const {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(velocitySize());
  Eigen::VectorXd withInput(velocitySize());
  motionResidual(t, q, v, zero, Eigen::VectorXd::Zero(inputSize()), Bu);
  motionResidual(t, q, v, zero, u, withInput);
  Bu -= withInput;
}

void ConstrainedSystem::jacobianRateTimesVelocity(ConstVectorRef q, ConstVectorRef v, VectorRef jdotV) const {
  const int nq = positionSize();
  Eigen::VectorXd qdot(nq);
  positionRate(q, v, qdot);
  const double speed = qdot.norm();
  jdotV.setZero();
  if (speed == 0.0) return;
  // ε scaled to the motion so that tiny and large speeds both keep the O(ε²) truncation small.
  const double eps = 1e-5 / std::max(1.0, speed);
  Eigen::MatrixXd phiQp, Jp, phiQm, Jm;
  constraintJacobians(q + eps * qdot, phiQp, Jp);
  constraintJacobians(q - eps * qdot, phiQm, Jm);
  jdotV = (Jp - Jm) * v / (2.0 * eps);
}

GglDae::GglDae(const ConstrainedSystem& system)
    : system_(system),
      nq_(system.positionSize()),
      nv_(system.velocitySize()),
      nc_(system.constraintSize()) {}

void GglDae::checkStateArguments(const char* function, ConstVectorRef y, ConstVectorRef yp, ConstVectorRef u) const {
  checkSize(function, "y", y.size(), size());
  checkSize(function, "yp", yp.size(), size());
  checkSize(function, "u", u.size(), system_.inputSize());
}

void GglDae::checkConfigurationArguments(const char* function, ConstVectorRef q, ConstVectorRef v,
                                         std::initializer_list<std::pair<const char*, ConstVectorRef>> inputs) const {
  checkSize(function, "q", q.size(), nq_);
  checkSize(function, "v", v.size(), nv_);
  for (const auto& [name, u] : inputs) checkSize(function, name, u.size(), system_.inputSize());
}

Eigen::VectorXd GglDae::differentialIds() const {
  Eigen::VectorXd ids = Eigen::VectorXd::Zero(size());
  ids.head(nq_ + nv_).setOnes();
  return ids;
}

Eigen::VectorXd GglDae::absoluteTolerances(double state, double multipliers) const {
  Eigen::VectorXd tolerances = Eigen::VectorXd::Constant(size(), multipliers);
  tolerances.head(nq_ + nv_).setConstant(state);
  return tolerances;
}

void GglDae::residual(double t, ConstVectorRef y, ConstVectorRef yp, ConstVectorRef u, VectorRef r) const {
  checkStateArguments("GglDae::residual", y, yp, u);
  checkSize("GglDae::residual", "r", r.size(), size());
  const auto q = y.segment(0, nq_);
  const auto v = y.segment(nq_, nv_);
  const auto lambda = y.segment(nq_ + nv_, nc_);
  const auto mu = y.segment(nq_ + nv_ + nc_, nc_);
  system_.constraintJacobians(q, phiQ_, J_);

  auto rq = r.segment(0, nq_);
  system_.positionRate(q, v, rq);
  rq = yp.segment(0, nq_) - rq;
  rq.noalias() += phiQ_.transpose() * mu;

  auto rv = r.segment(nq_, nv_);
  system_.motionResidual(t, q, v, yp.segment(nq_, nv_), u, rv);
  rv.noalias() -= J_.transpose() * lambda;

  system_.constraints(q, r.segment(nq_ + nv_, nc_));
  r.segment(nq_ + nv_ + nc_, nc_).noalias() = J_ * v;
}

void GglDae::jacobian(double t, double cj, ConstVectorRef y, ConstVectorRef yp, ConstVectorRef u,
                      Eigen::MatrixXd& J) const {
  checkStateArguments("GglDae::jacobian", y, yp, u);
  const int n = size(), differential = nq_ + nv_;
  J.resize(n, n);
  r0_.resize(n);
  r1_.resize(n);
  residual(t, y, yp, u, r0_);
  yPerturbed_ = y;
  ypPerturbed_ = yp;
  constexpr double kRootEpsilon = 1.4901161193847656e-08;  // √ε: balances truncation and rounding
  for (int j = 0; j < differential; ++j) {
    const double delta = kRootEpsilon * std::max(1.0, std::abs(y[j]));
    yPerturbed_[j] += delta;
    ypPerturbed_[j] += cj * delta;
    residual(t, yPerturbed_, ypPerturbed_, u, r1_);
    J.col(j) = (r1_ - r0_) / delta;
    yPerturbed_[j] = y[j];
    ypPerturbed_[j] = yp[j];
  }
  // The scratch holds Φ_q and J of the last perturbed q: evaluate them at q itself.
  system_.constraintJacobians(y.segment(0, nq_), phiQ_, J_);
  J.rightCols(2 * nc_).setZero();
  J.block(nq_, differential, nv_, nc_) = -J_.transpose();
  J.block(0, differential + nc_, nq_, nc_) = phiQ_.transpose();
}

void GglDae::factorSaddlePoint(ConstVectorRef q, SaddlePointFactorization& f) const {
  Eigen::MatrixXd M, phiQ, J;
  system_.massMatrix(q, M);
  system_.constraintJacobians(q, phiQ, J);
  f.factor(M, J);
}

void GglDae::accelerations(double t, ConstVectorRef q, ConstVectorRef v, ConstVectorRef u,
                           Eigen::VectorXd& vdot, Eigen::VectorXd& lambda) const {
  checkConfigurationArguments("GglDae::accelerations", q, v, {{"u", u}});
  Eigen::VectorXd rhs(nv_ + nc_), bias(nv_);
  system_.motionResidual(t, q, v, Eigen::VectorXd::Zero(nv_), u, bias);  // h − B u
  Eigen::VectorXd jdotV(nc_);
  system_.jacobianRateTimesVelocity(q, v, jdotV);
  rhs.head(nv_) = -bias;
  rhs.tail(nc_) = -jdotV;
  SaddlePointFactorization f;
  factorSaddlePoint(q, f);
  const Eigen::VectorXd x = f.solve(rhs);
  vdot = x.head(nv_);
  lambda = x.tail(nc_);
}

void GglDae::inputJump(double t, ConstVectorRef q, ConstVectorRef v, ConstVectorRef uBefore, ConstVectorRef uAfter,
                       Eigen::VectorXd& valueJump, Eigen::VectorXd& rateJump, Eigen::VectorXd& curvatureJump) const {
  checkConfigurationArguments("GglDae::inputJump", q, v, {{"uBefore", uBefore}, {"uAfter", uAfter}});
  // The saddle-point system is linear in u: [M −Jᵀ; J 0] (Δv̇, Δλ) = (B Δu, 0).
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nv_ + nc_);
  system_.inputForces(t, q, v, uAfter - uBefore, rhs.head(nv_));
  // The offset only needs to smooth the kink, not to be exact (IDA still solves the DAE itself):
  // a factorisation of a q a little away is good enough and spares a mass matrix per step.
  constexpr double kJumpFactorizationReach = 1e-3;  // max |Δq|
  if (jumpQ_.size() != nq_ || (q - jumpQ_).cwiseAbs().maxCoeff() > kJumpFactorizationReach) {
    factorSaddlePoint(q, jumpFactorization_);
    jumpQ_ = q;
  }
  const Eigen::VectorXd jump = jumpFactorization_.solve(rhs), dvdot = jump.head(nv_);
  valueJump = Eigen::VectorXd::Zero(size());
  valueJump.segment(nq_ + nv_, nc_) = jump.tail(nc_);
  rateJump = Eigen::VectorXd::Zero(size());
  curvatureJump = Eigen::VectorXd::Zero(size());
  rateJump.segment(nq_, nv_) = dvdot;
  Eigen::VectorXd dqddot(nq_);
  system_.positionRate(q, dvdot, dqddot);  // q̈ = d/dt (G v) jumps by G Δv̇ (G is linear in v)
  curvatureJump.head(nq_) = dqddot;
}

void GglDae::continueAcrossInputJump(DaeIntegrator& ida, ConstVectorRef uBefore, ConstVectorRef uAfter) const {
  if (ida.size() != size()) throw InvalidInputError("GglDae::continueAcrossInputJump: the integrator is not of this DAE");
  Eigen::VectorXd valueJump, rateJump, curvatureJump;
  inputJump(ida.time(), ida.y().head(nq_), ida.y().segment(nq_, nv_), uBefore, uAfter, valueJump, rateJump,
            curvatureJump);
  ida.continueAcrossJump(valueJump, rateJump, curvatureJump);
}

void GglDae::consistentValues(double t, ConstVectorRef q, ConstVectorRef v, ConstVectorRef u,
                              Eigen::VectorXd& y, Eigen::VectorXd& yp) const {
  checkConfigurationArguments("GglDae::consistentValues", q, v, {{"u", u}});
  jumpQ_.resize(0);  // a (re)start: the system may have changed (a support exchange, a new load)
  Eigen::VectorXd vdot, lambda;
  accelerations(t, q, v, u, vdot, lambda);
  y = Eigen::VectorXd::Zero(size());
  yp = Eigen::VectorXd::Zero(size());
  y.segment(0, nq_) = q;
  y.segment(nq_, nv_) = v;
  y.segment(nq_ + nv_, nc_) = lambda;
  Eigen::VectorXd qdot(nq_);
  system_.positionRate(q, v, qdot);
  yp.segment(0, nq_) = qdot;
  yp.segment(nq_, nv_) = vdot;
}

Eigen::VectorXd GglDae::convergedDriftMultiplier(ConstVectorRef y, ConstVectorRef yp) const {
  const auto q = y.segment(0, nq_);
  Eigen::MatrixXd phiQ, J;
  system_.constraintJacobians(q, phiQ, J);
  Eigen::VectorXd defect(nq_);
  system_.positionRate(q, y.segment(nq_, nv_), defect);
  defect = yp.segment(0, nq_) - defect;
  return -(phiQ * phiQ.transpose()).ldlt().solve(phiQ * defect);
}

double GglDae::constraintResidual(ConstVectorRef y) const {
  const auto q = y.segment(0, nq_);
  Eigen::VectorXd phi(nc_);
  system_.constraints(q, phi);
  Eigen::MatrixXd phiQ, J;
  system_.constraintJacobians(q, phiQ, J);
  const double velocityResidual = nc_ ? (J * y.segment(nq_, nv_)).cwiseAbs().maxCoeff() : 0.0;
  return std::max(nc_ ? phi.cwiseAbs().maxCoeff() : 0.0, velocityResidual);
}

double GglDae::energy(ConstVectorRef y) const { return system_.energy(y.segment(0, nq_), y.segment(nq_, nv_)); }

}  // namespace mechsim::core
