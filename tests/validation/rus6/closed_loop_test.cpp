// rus6.md §10 test 22, closed loop: task-space computed torque on the forward-dynamics DAE with a
// 1 ms sample-and-hold, K_p = 400 s⁻², K_d = 40 s⁻¹, the orientation error taken as the rotation
// vector of Qd·Qᵀ, rtol 1e-8 (the default), both assembly modes, over the 10 s thesis trajectory.
// The controller works on rotation matrices and angular velocities, so the Z-Y-Z singularity of
// the start pose (θ = 0) never enters (the scenario's Z-Y-Z PD is covered by scenario_test.cpp).
#include <gtest/gtest.h>

#include "mechsim/test/horizon.hpp"
#include "rus6_test_helpers.hpp"

namespace {

using namespace mechsim::rus6;
using namespace mechsim::rus6::test;

constexpr double kKp = 400.0, kKd = 40.0, kStep = 1e-3;

Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

// The commanded motion: measured pose and twist, PD-corrected desired accelerations.
PlatformMotion computedTorqueCommand(const PlatformMotion& measured, const PlatformMotion& desired) {
  PlatformMotion c = measured;
  c.a = desired.a + kKd * (desired.v - measured.v) + kKp * (desired.r - measured.r);
  c.alpha = desired.alpha + kKd * (desired.omega - measured.omega) + kKp * rotationVector(desired.Q * measured.Q.transpose());
  return c;
}

struct LoopResult {
  double position = 0, orientation = 0;  // worst pose errors (m, rad)
  double forceGap = 0, forceScale = 0;   // worst |λ − F9_ID| at each restart, largest |F9_ID| (N)
  double forceToDesired = 0;             // worst |λ − F9 of the trajectory's own inverse dynamics| (N)
  int branchChanges = 0;
};

LoopResult runClosedLoop(const Model& model, AssemblyMode mode, double horizon) {
  const ToolLoad load = toolLoadOf(model.parameters());
  const Branch branch = assemblyBranch(mode);
  Vector6d held = trajectoryTorques(model, 0.0, mode);
  ForwardSimulation sim(model, load, [&held](double, mechsim::core::ConstVectorRef, mechsim::core::ConstVectorRef) { return held; });
  const IkSolution start = solveTrajectory(model, 0.0, mode);
  sim.start(0.0, start);
  LoopResult out;
  const int steps = static_cast<int>(std::lround(horizon / kStep));
  IkSolution command;
  DynamicsResult id, desiredId;
  for (int k = 0; k < steps; ++k) {
    const double t = k * kStep;
    const IkSolution measured = sim.state();
    const IkSolution desired = solveTrajectory(model, t, mode);
    inverseKinematics(model, computedTorqueCommand(measured.platform, desired.platform), branch, IkLevel::acceleration,
                      command);
    inverseDynamics(model, command, load, id);
    held = id.tau;
    sim.restart(t, sim.y());  // the held torque changes at the communication point
    inverseDynamics(model, desired, load, desiredId);
    for (int i = 0; i < kLegs; ++i) {
      const Eigen::Vector3d lambda = sim.y().segment<3>(ForwardDynamicsSystem::kPositions +
                                                        ForwardDynamicsSystem::kVelocities + 3 * i);
      out.forceGap = std::max(out.forceGap, (lambda - id.legs[i].F9).norm());
      out.forceToDesired = std::max(out.forceToDesired, (lambda - desiredId.legs[i].F9).norm());
      out.forceScale = std::max(out.forceScale, id.legs[i].F9.norm());
    }
    sim.advanceTo(t + kStep);
    const IkSolution after = sim.state();
    const PoseError e = poseError(after.platform, solveTrajectory(model, t + kStep, mode).platform);
    out.position = std::max(out.position, e.position);
    out.orientation = std::max(out.orientation, e.orientation);
    for (int i = 0; i < kLegs; ++i) out.branchChanges += after.legs[i].sigma != start.legs[i].sigma;
  }
  return out;
}

TEST(Rus6ClosedLoop, ComputedTorqueTracksTheThesisTrajectory) {
  const Model model = makeModel();
  const double horizon = mechsim::test::simulatedHorizon(10.0, 1.0);
  for (AssemblyMode mode : kModes) {
    const LoopResult r = runClosedLoop(model, mode, horizon);
    // The bounds of rus6.md §10 test 22. The loop rejects the error each 1 ms hold leaves (O(h²·jerk) and the
    // torque change along the step); measured 1.8e-6 m and 7.3e-6 rad in both modes.
    EXPECT_LE(r.position, 1e-5) << modeName(mode);
    EXPECT_LE(r.orientation, 1e-4) << modeName(mode);
    EXPECT_EQ(r.branchChanges, 0) << modeName(mode) << ": a crank changed its branch sigma_i";
    // At each restart the plant's λ comes from [M −Jᵀ; J 0] under the held torque; inverse ↔ forward
    // consistency makes it the F9 the inverse dynamics computed for that torque (1e-8 relative, as
    // the inverse ↔ forward test).
    EXPECT_LE(r.forceGap, 1e-8 * r.forceScale) << modeName(mode);
    // And it follows the trajectory's own F9(t): the gap is the PD correction's force, of the order
    // of K_p·(tracking error)·mass, here < 1e-3 of the largest joint force.
    EXPECT_LE(r.forceToDesired, 1e-3 * r.forceScale) << modeName(mode);
    std::printf("closed loop %s over %.0f s: %.3g m, %.3g rad, |lambda - F9_id| %.3g N, |lambda - F9_d| %.3g N of %.3g N\n",
                modeName(mode), horizon, r.position, r.orientation, r.forceGap, r.forceToDesired, r.forceScale);
  }
}

}  // namespace
