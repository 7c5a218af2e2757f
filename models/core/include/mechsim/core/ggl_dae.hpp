#pragma once
// The stabilized index-2 (Gear–Gupta–Leimkuhler) form of a constrained mechanical system, ready for
// DaeIntegrator:
//
//   y = (q, v, λ, μ),  sizes nq, nv, nc, nc
//   F_q = q̇ − G(q) v + Φ_q(q)ᵀ μ           (μ keeps q on Φ = 0; it is zero on the exact solution)
//   F_v = M(q) v̇ + h(q, v) − B u − J(q)ᵀ λ   (J = Φ_q G: constraint Jacobian w.r.t. v)
//   F_λ = Φ(q)
//   F_μ = J(q) v
//
// q and v are differential, λ and μ algebraic. A mechanism implements ConstrainedSystem; GglDae
// turns it into the residual, the differential-id vector and consistent initial values.
#include <Eigen/Core>
#include <initializer_list>
#include <utility>

#include "mechsim/core/dae_integrator.hpp"
#include "mechsim/core/saddle_point.hpp"

namespace mechsim::core {

class ConstrainedSystem {
 public:
  virtual ~ConstrainedSystem() = default;
  virtual int positionSize() const = 0;    // nq
  virtual int velocitySize() const = 0;    // nv
  virtual int constraintSize() const = 0;  // nc
  virtual int inputSize() const = 0;       // nu

  // q̇ = G(q) v (G = I when q and v are the same coordinates).
  virtual void positionRate(ConstVectorRef q, ConstVectorRef v, VectorRef qdot) const = 0;
  // Φ(q) (nc).
  virtual void constraints(ConstVectorRef q, VectorRef phi) const = 0;
  // Φ_q = ∂Φ/∂q (nc × nq) and J = Φ_q G (nc × nv).
  virtual void constraintJacobians(ConstVectorRef q, Eigen::MatrixXd& phiQ, Eigen::MatrixXd& J) const = 0;
  // r = M(q) v̇ + h(q, v) − B u (nv): the equations of motion without the constraint forces, so an
  // implementation may use a recursive inverse-dynamics pass instead of forming M.
  virtual void motionResidual(double t, ConstVectorRef q, ConstVectorRef v, ConstVectorRef vdot,
                              ConstVectorRef u, VectorRef r) const = 0;
  // B u (nv), the generalized forces of the inputs, used for the jump of the held inputs. The default
  // is motionResidual at u = 0 minus at u (exact, the residual is affine in u); override it where B is
  // known, which spares two dynamics passes per communication step.
  virtual void inputForces(double t, ConstVectorRef q, ConstVectorRef v, ConstVectorRef u, VectorRef Bu) const;
  // M(q) (nv × nv), used for consistent accelerations. The default evaluates motionResidual nv + 1
  // times (exact, since motionResidual is linear in v̇).
  virtual void massMatrix(ConstVectorRef q, Eigen::MatrixXd& M) const;
  // J̇(q, v) v (nc), the velocity-product term of the acceleration constraint J v̇ + J̇ v = 0. The
  // default takes a central difference of J along q̇ = G v (error ~1e-10 relative); override it with
  // the analytic term where that matters.
  virtual void jacobianRateTimesVelocity(ConstVectorRef q, ConstVectorRef v, VectorRef jdotV) const;
  // Kinetic + potential energy.
  virtual double energy(ConstVectorRef q, ConstVectorRef v) const = 0;
};

// Holds scratch space for the residual (the hot path of IDA), so use one GglDae per integrator
// and thread.
class GglDae {
 public:
  explicit GglDae(const ConstrainedSystem& system);

  int size() const noexcept { return nq_ + nv_ + 2 * nc_; }
  Eigen::VectorXd differentialIds() const;
  // Absolute tolerances for DaeOptions::absoluteTolerances: `state` for q and v, `multipliers` for
  // λ and μ. The multipliers are outside the error test but inside IDA's Newton convergence test,
  // where their corrections carry rounding of order eps/h² (index 2); a tight tolerance on them
  // makes the corrector fail at small steps, so give them a loose one (e.g. 1 in their units).
  Eigen::VectorXd absoluteTolerances(double state, double multipliers) const;
  // F(t, y, y') with inputs u held.
  void residual(double t, ConstVectorRef y, ConstVectorRef yp, ConstVectorRef u, VectorRef r) const;
  // The Newton matrix J = ∂F/∂y + cj ∂F/∂y' for DaeIntegrator. F is linear in λ and μ, so their
  // columns are exact (−Jᵀ in the motion rows, Φ_qᵀ in the position rows); the q and v columns are
  // forward differences of F perturbing y_j by δ and y'_j by cj δ together (δ = √ε max(1, |y_j|)),
  // as IDA's own difference quotient does: nq + nv + 1 residual evaluations instead of n + 1.
  void jacobian(double t, double cj, ConstVectorRef y, ConstVectorRef yp, ConstVectorRef u, Eigen::MatrixXd& J) const;
  // Residual evaluations one jacobian() call makes.
  int jacobianResidualEvaluations() const noexcept { return nq_ + nv_ + 1; }

  // Given (q, v) that satisfy Φ = 0 and J v = 0, solves [M −Jᵀ; J 0] (v̇, λ) = (B u − h, −J̇ v) and
  // returns y = (q, v, λ, 0), y' = (G v, v̇, 0, 0). J̇ v is found by differentiating J v along v.
  void consistentValues(double t, ConstVectorRef q, ConstVectorRef v, ConstVectorRef u, Eigen::VectorXd& y,
                        Eigen::VectorXd& yp) const;
  // Accelerations and multipliers at (q, v) under u, from the same saddle-point system.
  void accelerations(double t, ConstVectorRef q, ConstVectorRef v, ConstVectorRef u, Eigen::VectorXd& vdot,
                     Eigen::VectorXd& lambda) const;

  // What a step of the held input from uBefore to uAfter at (t, q, v) does to the solution, for
  // DaeIntegrator::continueAcrossJump: q and v stay continuous, v̇ and λ jump by (Δv̇, Δλ) (the
  // saddle-point system under the input difference) and q̈ = d/dt (G v) by G Δv̇ (μ stays 0).
  // The saddle-point matrix is refactored only when q has moved by more than 1e-3 since.
  // valueJump = (0, 0, Δλ, 0), rateJump = (0, Δv̇, 0, 0), curvatureJump = (G Δv̇, 0, 0, 0).
  void inputJump(double t, ConstVectorRef q, ConstVectorRef v, ConstVectorRef uBefore, ConstVectorRef uAfter,
                 Eigen::VectorXd& valueJump, Eigen::VectorXd& rateJump, Eigen::VectorXd& curvatureJump) const;
  // inputJump at the current point of `ida` (which integrates this DAE), handed to
  // ida.continueAcrossJump: how a plant goes on when its held input steps from uBefore to uAfter.
  void continueAcrossInputJump(DaeIntegrator& ida, ConstVectorRef uBefore, ConstVectorRef uAfter) const;

  // The drift multiplier that solves F_q = 0 in least squares for given (q, q̇, v):
  // μ* = −(Φ_q Φ_qᵀ)⁻¹ Φ_q (q̇ − G v). It measures how far the discrete q̇ leaves the constraint
  // manifold (BDF: ~ local error / h). IDA's own μ iterate equals it only up to the Newton
  // tolerance on μ, which the index-2 rounding keeps loose (see absoluteTolerances).
  Eigen::VectorXd convergedDriftMultiplier(ConstVectorRef y, ConstVectorRef yp) const;

  // Max-norm of Φ(q) and J(q) v.
  double constraintResidual(ConstVectorRef y) const;
  double energy(ConstVectorRef y) const;

  Eigen::Map<const Eigen::VectorXd> q(const Eigen::VectorXd& y) const { return {y.data(), nq_}; }
  Eigen::Map<const Eigen::VectorXd> v(const Eigen::VectorXd& y) const { return {y.data() + nq_, nv_}; }
  Eigen::Map<const Eigen::VectorXd> lambda(const Eigen::VectorXd& y) const {
    return {y.data() + nq_ + nv_, nc_};
  }

 private:
  // Size checks of the entry points (InvalidInputError naming the function and the argument).
  void checkStateArguments(const char* function, ConstVectorRef y, ConstVectorRef yp, ConstVectorRef u) const;
  void checkConfigurationArguments(const char* function, ConstVectorRef q, ConstVectorRef v,
                                   std::initializer_list<std::pair<const char*, ConstVectorRef>> inputs) const;
  void factorSaddlePoint(ConstVectorRef q, SaddlePointFactorization& f) const;  // [M −Jᵀ; J 0] at q

  const ConstrainedSystem& system_;
  int nq_, nv_, nc_;
  mutable Eigen::MatrixXd phiQ_, J_;  // residual scratch, sized on first use
  mutable Eigen::VectorXd r0_, r1_, yPerturbed_, ypPerturbed_;  // jacobian scratch
  // inputJump's saddle-point factorisation and the q it belongs to (cleared by consistentValues).
  mutable SaddlePointFactorization jumpFactorization_;
  mutable Eigen::VectorXd jumpQ_;
};

}  // namespace mechsim::core
