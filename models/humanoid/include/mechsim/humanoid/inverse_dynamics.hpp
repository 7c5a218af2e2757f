#pragma once
// Humanoid inverse dynamics (humanoid.md §10.3–10.5): NOC (or RNEA) in thesis mode (1 N vertical foot
// force on each stance foot, base rows reported and ignored) or physical mode (the stance-foot
// ground wrench solved from the base rows), with the centre of pressure (= ZMP for a flat foot)
// and flags for when the weld would not hold in reality.
#include <limits>
#include <string>

#include "mechsim/humanoid/noc.hpp"

namespace mechsim::humanoid {

enum class IdMethod { noc, rnea };

// Ground wrench on one foot: moment about the sole point S and force, world frame.
struct ContactWrench {
  bool active = false;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero(), force = Eigen::Vector3d::Zero();
  // The centre of pressure (= ZMP of a flat foot) exists only with a normal force: copDefined is
  // false when f_n <= contact.min_normal_force, and cop is then the sole point S (finite, so that
  // it records and plots, but flagged; never NaN).
  Eigen::Vector3d cop = Eigen::Vector3d::Zero();
  bool copDefined = false;
  bool normalPositive = true, copInsideSole = true, withinFriction = true;
  bool holds() const { return normalPositive && copInsideSole && withinFriction; }
  // Distance of the CoP from the nearest sole edge, negative outside (−∞ if undefined) [m].
  double soleMargin = 0.0;
};

// Fills w.cop and the weld flags from w.moment (about S) and w.force: CoP = S + Q12(−n_y/f_z, n_x/f_z, 0)
// in the foot frame Q12, inside the sole rectangle of the parameters, friction cone of contact.friction.
void evaluateContact(const HumanoidParameters& p, const Eigen::Vector3d& S, const Eigen::Matrix3d& Q12, ContactWrench& w);

struct InverseDynamicsResult {
  Eigen::Matrix<double, kJoints, 1> tau;  // ν order 6 … 27, toe locking torques included
  Eigen::Matrix<double, 6, 1> baseResidual;  // [moment about c; force]
  ContactWrench foot[2];
  std::string warning;  // empty when nothing is worth reporting
};

class HumanoidInverseDynamics {
 public:
  explicit HumanoidInverseDynamics(const HumanoidModel& model, IdMethod method = IdMethod::noc);

  // q (29), ν, ν̇ (28); stance[side]; mode from the parameters.
  void compute(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& vdot, const bool stance[2],
               InverseDynamicsResult& result);

 private:
  // b with the thesis-mode foot forces (or none).
  Eigen::VectorXd bias(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& vdot,
                       const bool thesisForce[2]);

  const HumanoidModel& model_;
  IdMethod method_;
  NocDynamics noc_;
  core::TreeData data_;
  std::vector<core::Vector6d> fext_;
  Eigen::VectorXd wE_;
  Eigen::MatrixXd J_;
};

}  // namespace mechsim::humanoid
