// The walk scenario's control loop (scenarios/humanoid_walk.yaml: the law of walk_loop.hpp on the
// plant's state, the plant holding the torques over the 1 ms step) as the map τ_k → τ_{k+1}.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <cstdio>
#include <vector>

#include <Eigen/Eigenvalues>

#include "mechsim/humanoid/forward_dynamics.hpp"
#include "walk_loop.hpp"

namespace mechsim::test {
namespace {

using namespace humanoid;

// The law closed over the plant, which holds the torques over each step.
class WalkLoop {
 public:
  explicit WalkLoop(const HumanoidModel& m) : law_(m), fd_(m) {
    Eigen::VectorXd q, v, a;
    Side stance;
    law_.reference(0.0, q, v, a, stance);
    fd_.initialize(0.0, q, v, Eigen::VectorXd::Zero(kJoints));
  }
  Eigen::VectorXd torques(double t, PdGains g) { return law_.command(t, g, fd_.q(), fd_.v(), *fd_.stance()); }
  void hold(const Eigen::VectorXd& tau, double t, double h) {
    fd_.setInput(tau);
    fd_.advanceTo(t + h);
  }
  HumanoidForwardDynamics& plant() { return fd_; }

 private:
  WalkLaw law_;
  HumanoidForwardDynamics fd_;
};

TEST(HumanoidClosedLoop, OneStepTorqueMapHasTheGainOfThePdLawOverTheHold) {
  // By hand: the inverse dynamics inverts the plant's welded dynamics exactly, so a torque error δτ
  // held over h moves the joints by δν̇ = M_c⁻¹ δτ (M_c: the joint-space inertia under the weld),
  // δv = h M_c⁻¹ δτ, δq = h²/2 M_c⁻¹ δτ; the PD answers δa = −kd δv − kp δq, which the inverse
  // dynamics turns back into δτ' = M_c δa = −(kd h + kp h²/2) δτ, plus the state dependence of the
  // bias forces, O(h) smaller. The locked toes put their torque into the lock (no motion): zero
  // columns. A one-step oscillation needs an eigenvalue near −1, e.g. from feeding back a quantity
  // of the held torque itself (ν̇, λ) or a delay in the exchange; the scenario's gains give 0.0402.
  // (Not across a support exchange: there a landing foot's joint turns from one that moves the foot
  // into one that moves the whole body; measured spectral radius 5.6 over that one step.)
  const HumanoidModel m;
  WalkLoop loop(m);
  const double h = 1e-3;
  const PdGains scenario{400.0, 40.0};
  const int k0 = 50;  // mid single support, after the start-up transient
  for (int k = 0; k < k0; ++k) loop.hold(loop.torques(k * h, scenario), k * h, h);
  const double t = k0 * h;
  const std::vector<double> state = loop.plant().saveState();
  for (const PdGains g : {scenario, PdGains{4000.0, 400.0}}) {
    const Eigen::VectorXd tau = loop.torques(t, g);
    loop.hold(tau, t, h);
    const Eigen::VectorXd next = loop.torques(t + h, g);
    Eigen::MatrixXd G(kJoints, kJoints);
    const double d = 1e-2;  // N.m: δτ' ~ 4e-4 N.m, far above the 1e-8 rtol's error in the state
    for (int j = 0; j < kJoints; ++j) {
      loop.plant().restoreState(state);
      Eigen::VectorXd u = tau;
      u[j] += d;
      loop.hold(u, t, h);
      G.col(j) = (loop.torques(t + h, g) - next) / d;
    }
    loop.plant().restoreState(state);
    const Eigen::VectorXcd eig = G.eigenvalues();
    const double expected = g.kd * h + g.kp * h * h / 2;
    double radius = 0.0, mostPositive = -1.0;
    for (const std::complex<double>& e : eig) {
      radius = std::max(radius, std::abs(e));
      mostPositive = std::max(mostPositive, e.real());
    }
    // 10 %: the bias forces' state dependence, measured 1-7 % along the walk at the scenario's gains.
    EXPECT_NEAR(radius, expected, 0.1 * expected) << "kp " << g.kp << " kd " << g.kd;
    // The PD law gives −(kd h + kp h²/2) and the toes 0: nothing on the positive side beyond the
    // same 10 %.
    EXPECT_LT(mostPositive, 0.1 * expected) << "kp " << g.kp << " kd " << g.kd;
    std::printf("walk loop at t = %.3f s, kp %.0f, kd %.0f: spectral radius of dtau_{k+1}/dtau_k %.4f "
                "(kd h + kp h^2/2 = %.4f), largest real part %.1e\n",
                t, g.kp, g.kd, radius, expected, mostPositive);
  }
}

}  // namespace
}  // namespace mechsim::test
