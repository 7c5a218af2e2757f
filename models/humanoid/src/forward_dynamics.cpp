#include "mechsim/humanoid/forward_dynamics.hpp"

#include <cmath>

#include <Eigen/Cholesky>

#include "mechsim/core/error.hpp"
#include "mechsim/core/tree_kinematics.hpp"

namespace mechsim::humanoid {

namespace {

Side other(Side s) { return s == Side::left ? Side::right : Side::left; }

// The system with its phase-0 support, so that GglDae sees the constraint count of the whole run
// (it stays constant: R1 has exactly one stance foot at any time).
HumanoidSystem& withInitialSupport(HumanoidSystem& system, const ForwardDynamicsOptions& o) {
  if (o.contact == ContactMode::alternating) system.setSupport(o.firstStance, {});
  else system.setSupport(std::nullopt, {});
  return system;
}

}  // namespace

HumanoidForwardDynamics::HumanoidForwardDynamics(const HumanoidModel& model, ForwardDynamicsOptions options)
    : model_(model),
      options_(options),
      system_(model),
      dae_(withInitialSupport(system_, options_)),
      u_(Eigen::VectorXd::Zero(kJoints)),
      uScratch_(kJoints),
      data_(model.tree()) {
  if (options_.contact == ContactMode::alternating && !(options_.stepTime > 0))
    throw core::InvalidInputError("humanoid forward dynamics: contact.step_time must be > 0");
}

HumanoidForwardDynamics::~HumanoidForwardDynamics() = default;

std::optional<Side> HumanoidForwardDynamics::scheduledStance(double t) const {
  if (options_.contact == ContactMode::none) return std::nullopt;
  const long k = static_cast<long>(std::floor(t / options_.stepTime + 1e-9));
  return k % 2 == 0 ? options_.firstStance : other(options_.firstStance);
}

const Eigen::VectorXd& HumanoidForwardDynamics::input(double t) {
  if (!inputFunction_) return u_;
  inputFunction_(t, uScratch_);
  return uScratch_;
}

void HumanoidForwardDynamics::initialize(double t0, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                         const Eigen::VectorXd& u) {
  if (q.size() != kNq || v.size() != kNv || u.size() != kJoints)
    throw core::InvalidInputError("humanoid forward dynamics: initialize needs q (29), v (28), u (22)");
  if (!q.allFinite() || !v.allFinite() || !u.allFinite() || !(q.head<4>().norm() > 1e-6))
    throw core::InvalidInputError("humanoid forward dynamics: initialize needs a finite state, inputs and a pelvis "
                                  "quaternion of norm > 1e-6");
  u_ = u;
  // Positions onto the constraints: the locks are coordinates, the weld is taken where the foot is.
  Eigen::VectorXd q0 = q;
  q0.head<4>().normalize();
  for (Side s : {Side::left, Side::right})
    if (model_.toeLocked(s)) q0[model_.leg(s).v0 + 6 + 1] = model_.toeLockValue(s);  // q has one entry more than ν
  initialPositionCorrection_ = (q0 - q).cwiseAbs().maxCoeff();
  const std::optional<Side> stance = scheduledStance(t0);
  WeldTarget target;
  if (stance) {
    core::forwardKinematics(model_.tree(), data_, q0);
    target = StanceWeld(model_).pose(data_, *stance);
  }
  system_.setSupport(stance, target);
  core::DaeOptions o;
  o.relativeTolerance = options_.rtol;
  o.absoluteTolerances = Eigen::VectorXd::Constant(dae_.size(), options_.multiplierTolerance);
  o.absoluteTolerances.head(kNq + kNv).setConstant(options_.atol);
  o.initialStepSize = options_.initialStepSize;
  o.jacobianReuseCjChange = options_.jacobianReuseCjChange;
  o.newtonConvergenceCoefficient = options_.newtonConvergenceCoefficient;
  o.residualsPerJacobian = dae_.jacobianResidualEvaluations();
  ida_ = std::make_unique<core::DaeIntegrator>(
      dae_.size(),
      [this](double t, core::ConstVectorRef y, core::ConstVectorRef yp, core::VectorRef r) {
        dae_.residual(t, y, yp, input(t), r);
      },
      dae_.differentialIds(), o,
      [this](double t, double cj, core::ConstVectorRef y, core::ConstVectorRef yp, Eigen::MatrixXd& J) {
        dae_.jacobian(t, cj, y, yp, input(t), J);  // exact multiplier columns
      });
  impacts_.clear();
  initialProjection_ = ImpactReport{};
  initialProjection_.time = t0;
  if (stance) initialProjection_.stance = *stance;
  reinitialize(t0, q0, projectVelocity(q0, v, initialProjection_));
  // The torques of the first step are computed from the outputs of this state (they are rarely u):
  // the first step restarts with consistent v̇, λ under the torques it actually gets.
  restartPending_ = true;
}

Eigen::VectorXd HumanoidForwardDynamics::projectVelocity(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                                         ImpactReport& report) const {
  Eigen::MatrixXd M, phiQ, J;
  system_.massMatrix(q, M);
  system_.constraintJacobians(q, phiQ, J);
  // ν⁺ = ν − M⁻¹Jᵀ (J M⁻¹ Jᵀ)⁻¹ J ν: the closest ν in the kinetic metric with J ν⁺ = 0.
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  const Eigen::MatrixXd MinvJt = llt.solve(J.transpose());
  const Eigen::VectorXd Jv = J * v;
  const Eigen::VectorXd vPlus = J.rows() ? Eigen::VectorXd(v - MinvJt * (J * MinvJt).ldlt().solve(Jv)) : v;
  report.impactVelocity = Jv.norm();
  report.kineticEnergyLoss = 0.5 * (v.dot(M * v) - vPlus.dot(M * vPlus));
  return vPlus;
}

Eigen::VectorXd HumanoidForwardDynamics::lambdaUnder(const Eigen::VectorXd& u) const {
  if (!ida_) throw core::InvalidInputError("humanoid forward dynamics: lambdaUnder before initialize");
  Eigen::VectorXd vdot, lambda;
  dae_.accelerations(time(), q(), v(), u, vdot, lambda);
  return lambda;
}

void HumanoidForwardDynamics::reinitialize(double t, Eigen::VectorXd q, Eigen::VectorXd v) {
  Eigen::VectorXd y, yp;
  dae_.consistentValues(t, q, v, input(t), y, yp);
  ida_->reinitialize(t, y, yp);
}

void HumanoidForwardDynamics::setInput(const Eigen::VectorXd& u) {
  if (u.size() != kJoints) throw core::InvalidInputError("humanoid forward dynamics: u needs 22 joint torques");
  inputFunction_ = nullptr;
  if (ida_ && !restartPending_ && u != u_) dae_.continueAcrossInputJump(*ida_, u_, u);  // λ, v̇, q̈ jump
  u_ = u;
}

void HumanoidForwardDynamics::setInputFunction(InputFunction f) {
  inputFunction_ = std::move(f);
  reinitialize(time(), q(), v());
}

void HumanoidForwardDynamics::switchSupport() {
  const Eigen::VectorXd q = this->q(), vMinus = v();
  const Side next = other(*system_.stance());
  core::forwardKinematics(model_.tree(), data_, q);
  system_.setSupport(next, StanceWeld(model_).pose(data_, next));
  ImpactReport r;
  r.time = time();
  r.stance = next;
  const Eigen::VectorXd vPlus = projectVelocity(q, vMinus, r);
  impacts_.push_back(r);
  reinitialize(time(), q, vPlus);
  restartPending_ = true;  // the next input belongs to the new support: restart consistently with it
}

void HumanoidForwardDynamics::advanceTo(double t) {
  if (!ida_) throw core::InvalidInputError("humanoid forward dynamics: advanceTo before initialize");
  if (restartPending_) reinitialize(time(), q(), v());  // consistent v̇, λ under the input now held
  restartPending_ = false;
  if (options_.contact == ContactMode::alternating) {
    const double Ts = options_.stepTime;
    for (;;) {
      const double next = (std::floor(time() / Ts + 1e-9) + 1.0) * Ts;
      if (next > t + 1e-12 * Ts) break;
      ida_->advanceTo(next);
      switchSupport();
      // t is this exchange up to round-off (e.g. 500 steps of 1 ms summed to 0.5 + 4e-16): IDA
      // refuses to integrate so short a remainder (IDA_ILL_INPUT, tout too close to t0).
      if (t <= next + 1e-12 * Ts) return;
    }
  }
  if (t > time()) ida_->advanceTo(t);
}

double HumanoidForwardDynamics::time() const { return ida_ ? ida_->time() : 0.0; }
Eigen::VectorXd HumanoidForwardDynamics::q() const { return ida_->y().head(kNq); }
Eigen::VectorXd HumanoidForwardDynamics::v() const { return ida_->y().segment(kNq, kNv); }
Eigen::VectorXd HumanoidForwardDynamics::vdot() const { return ida_->yp().segment(kNq, kNv); }
Eigen::VectorXd HumanoidForwardDynamics::lambda() const {
  return ida_->y().segment(kNq + kNv, system_.constraintSize());
}
double HumanoidForwardDynamics::constraintResidual() const { return dae_.constraintResidual(ida_->y()); }
double HumanoidForwardDynamics::energy() const { return dae_.energy(ida_->y()); }
core::DaeStatistics HumanoidForwardDynamics::statistics() const { return ida_->statistics(); }

std::vector<double> HumanoidForwardDynamics::saveState() const {
  restartPending_ = true;
  std::vector<double> s;
  s.push_back(time());
  s.push_back(system_.stance() ? static_cast<double>(*system_.stance()) : -1.0);
  const WeldTarget& w = system_.weldTarget();
  s.insert(s.end(), w.Q.data(), w.Q.data() + 9);
  s.insert(s.end(), w.S.data(), w.S.data() + 3);
  s.push_back(static_cast<double>(impacts_.size()));  // the impact history is part of the state
  for (const ImpactReport& r : impacts_)
    s.insert(s.end(), {r.time, static_cast<double>(r.stance), r.impactVelocity, r.kineticEnergyLoss});
  s.insert(s.end(), ida_->y().data(), ida_->y().data() + ida_->y().size());
  s.insert(s.end(), ida_->yp().data(), ida_->yp().data() + ida_->yp().size());
  return s;
}

void HumanoidForwardDynamics::restoreState(const std::vector<double>& s) {
  const auto n = static_cast<std::size_t>(dae_.size());
  const std::size_t impacts = s.size() > 14 ? static_cast<std::size_t>(s[14]) : 0, head = 15 + 4 * impacts;
  if (!ida_ || s.size() < 15 || s.size() != head + 2 * n)
    throw core::InvalidInputError("humanoid forward dynamics: saved state of the wrong size (or not initialised)");
  WeldTarget w;
  std::copy(s.begin() + 2, s.begin() + 11, w.Q.data());
  std::copy(s.begin() + 11, s.begin() + 14, w.S.data());
  system_.setSupport(s[1] < 0 ? std::nullopt : std::optional<Side>(static_cast<Side>(static_cast<int>(s[1]))), w);
  impacts_.resize(impacts);
  for (std::size_t i = 0; i < impacts; ++i) {
    const double* r = s.data() + 15 + 4 * i;
    impacts_[i] = {r[0], static_cast<Side>(static_cast<int>(r[1])), r[2], r[3]};
  }
  const Eigen::Map<const Eigen::VectorXd> y(s.data() + head, static_cast<Eigen::Index>(n)),
      yp(s.data() + head + n, static_cast<Eigen::Index>(n));
  ida_->reinitialize(s[0], y, yp);
  restartPending_ = true;  // as the saving run does
}

}  // namespace mechsim::humanoid
