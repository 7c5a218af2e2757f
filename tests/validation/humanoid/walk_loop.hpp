#pragma once
// The control law of scenarios/humanoid_walk.yaml in C++: the balanced gait (gait.balanced = true)
// through the leg IK gives the reference, a joint-space PD with feedforward (controller.pd22)
// commands the joint accelerations, and physical-mode RNEA with the weld-consistent pelvis
// acceleration (id.base_acceleration = stance_weld) turns them into the 22 torques on a given state.
#include "mechsim/humanoid/balance.hpp"
#include "mechsim/humanoid/inverse_dynamics.hpp"
#include "mechsim/humanoid/stance_weld.hpp"

namespace mechsim::test {

struct PdGains {
  double kp, kd;
};

class WalkLaw {
 public:
  explicit WalkLaw(const humanoid::HumanoidModel& m) : gait_(balanced(m)), ik_(m), id_(m), weld_(m) {}

  // The reference state at t (q 29, ν 28, ν̇ 28) and the gait's stance foot.
  void reference(double t, Eigen::VectorXd& q, Eigen::VectorXd& v, Eigen::VectorXd& a, humanoid::Side& stance) {
    const humanoid::GaitSample g = gait_.sample(t);
    ik_.solve(g.ikTarget(), humanoid::IkLevel::acceleration, q, v, a);
    stance = g.stance[0] ? humanoid::Side::left : humanoid::Side::right;
  }

  // The torques of the planned motion alone: the inverse dynamics on the reference (open loop).
  Eigen::VectorXd planned(double t) {
    Eigen::VectorXd q, v, a;
    humanoid::Side stance;
    reference(t, q, v, a, stance);
    return torques(q, v, a, stance);
  }

  // The closed-loop torques at t on the measured state (q, v) with the stance foot welded.
  Eigen::VectorXd command(double t, PdGains g, const Eigen::VectorXd& q, const Eigen::VectorXd& v, humanoid::Side stance) {
    Eigen::VectorXd qd, vd, ad;
    humanoid::Side planned;
    reference(t, qd, vd, ad, planned);
    Eigen::VectorXd a = Eigen::VectorXd::Zero(humanoid::kNv);
    a.tail<humanoid::kJoints>() = ad.tail<humanoid::kJoints>() +
                                  g.kd * (vd.tail<humanoid::kJoints>() - v.tail<humanoid::kJoints>()) +
                                  g.kp * (qd.tail<humanoid::kJoints>() - q.tail<humanoid::kJoints>());
    return torques(q, v, a, stance);
  }

 private:
  static humanoid::GaitParameters balanced(const humanoid::HumanoidModel& m) {
    humanoid::GaitParameters gp;  // as the gait component sets it
    gp.gravity = m.parameters().gravity;
    gp.ankleHeight = m.parameters().z1110 + m.parameters().z1312;
    gp.swayPivot = humanoid::balancedSwayPivot(m, gp);
    return gp;
  }

  // The joint accelerations of a (its pelvis rows are replaced by the weld's).
  Eigen::VectorXd torques(const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd a, humanoid::Side stance) {
    weld_.setBaseAcceleration(q, v, stance, a);
    const bool st[2] = {stance == humanoid::Side::left, stance == humanoid::Side::right};
    id_.compute(q, v, a, st, r_);
    return r_.tau;
  }

  humanoid::Gait gait_;
  humanoid::LegIk ik_;
  humanoid::HumanoidInverseDynamics id_;
  humanoid::StanceWeld weld_;
  humanoid::InverseDynamicsResult r_;
};

}  // namespace mechsim::test
