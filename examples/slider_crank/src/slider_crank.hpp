#pragma once
// The slider-crank model: a crank (angle θ from +x, actuated by torque τ at the pivot O), a rod
// (angle φ) and a slider on the x axis (position s, driven by an external force F along +x). The
// mechanism moves in the x-z plane with gravity along −z.
//
//   q = (θ, φ, s),  Φ(q) = ( a cos θ + b cos φ − s,  a sin θ + b sin φ ) = 0   (loop closure at B)
//
// One degree of freedom, three coordinates, two constraints: a real DAE. Kinematics and dynamics
// are closed form; the forward DAE is the GGL form of models/core (ConstrainedSystem).
#include <Eigen/Core>

#include "mechsim/core/ggl_dae.hpp"
#include "parameters.hpp"

namespace slider_crank {

// Generalized coordinates in q order, with the units of q, v and a.
struct CoordinateName {
  const char *name, *unit, *rateUnit, *accelerationUnit;
};
inline constexpr CoordinateName kCoordinates[3] = {{"crank.theta", "rad", "rad/s", "rad/s2"},
                                                   {"rod.phi", "rad", "rad/s", "rad/s2"},
                                                   {"slider.s", "m", "m/s", "m/s2"}};

// Assembly branch of the crank: above (θ ∈ (0, π)) or below (θ ∈ (−π, 0)) the slider axis.
enum class CrankBranch { above = 0, below = 1 };

class SliderCrank final : public mechsim::core::ConstrainedSystem {
 public:
  explicit SliderCrank(const Parameters& p);  // validates p
  const Parameters& parameters() const noexcept { return p_; }

  // Slider position x and its rates → q, v, a. Throws UnreachableError outside b − a < x < a + b and
  // SingularityError at a dead centre (crank and rod aligned).
  void inverseKinematics(double x, double xDot, double xDdot, CrankBranch branch, Eigen::Vector3d& q,
                         Eigen::Vector3d& v, Eigen::Vector3d& a) const;
  // Slider position from the crank angle alone (what an encoder on the motor tells).
  double forwardKinematics(double theta) const;
  // Crank torque and the force the slider exerts on the rod at B (x, z), for a consistent q, v, a and
  // the slider force F.
  void inverseDynamics(const Eigen::Vector3d& q, const Eigen::Vector3d& v, const Eigen::Vector3d& a, double force,
                       double& torque, Eigen::Vector2d& pinForce) const;

  // ConstrainedSystem: u = (τ, F).
  int positionSize() const override { return 3; }
  int velocitySize() const override { return 3; }
  int constraintSize() const override { return 2; }
  int inputSize() const override { return 2; }
  void positionRate(mechsim::core::ConstVectorRef q, mechsim::core::ConstVectorRef v,
                    mechsim::core::VectorRef qdot) const override;
  void constraints(mechsim::core::ConstVectorRef q, mechsim::core::VectorRef phi) const override;
  void constraintJacobians(mechsim::core::ConstVectorRef q, Eigen::MatrixXd& phiQ, Eigen::MatrixXd& J) const override;
  void motionResidual(double t, mechsim::core::ConstVectorRef q, mechsim::core::ConstVectorRef v,
                      mechsim::core::ConstVectorRef vdot, mechsim::core::ConstVectorRef u,
                      mechsim::core::VectorRef r) const override;
  void massMatrix(mechsim::core::ConstVectorRef q, Eigen::MatrixXd& M) const override;
  void jacobianRateTimesVelocity(mechsim::core::ConstVectorRef q, mechsim::core::ConstVectorRef v,
                                 mechsim::core::VectorRef jdotV) const override;
  double energy(mechsim::core::ConstVectorRef q, mechsim::core::ConstVectorRef v) const override;

 private:
  // Coriolis/centrifugal and gravity terms h(q, v) + ∂V/∂q of M v̇ + h + ∂V/∂q = B u + Jᵀλ.
  Eigen::Vector3d bias(mechsim::core::ConstVectorRef q, mechsim::core::ConstVectorRef v) const;

  Parameters p_;
};

}  // namespace slider_crank
