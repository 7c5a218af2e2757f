// rus6.md §10 tests 6, 8, 10: symmetry of the IK, the thesis's quaternion chains against the matrix
// chains, and the errors of rus6.md §5.8 (each naming the leg and the reason).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "mechsim/core/rotations.hpp"
#include "mechsim/rus6/inverse_dynamics.hpp"
#include "rus6_test_helpers.hpp"

namespace {

using namespace mechsim::rus6;
using namespace mechsim::rus6::test;
using mechsim::core::Rz;

PlatformMotion home() {
  PlatformMotion m;
  m.r = {0, 0, 0.3};
  return m;
}

TEST(Rus6IkSymmetry, HomePoseMirrorsOddAndEvenLegs) {
  const Model model = makeModel();
  for (AssemblyMode mode : kModes) {
    IkSolution ik;
    inverseKinematics(model, home(), assemblyBranch(mode), IkLevel::position, ik);
    for (int i = 0; i < kLegs; ++i) {
      const Eigen::Vector3d& own = ik.legs[i].k.theta;
      const Eigen::Vector3d& same = ik.legs[(i + 2) % kLegs].k.theta;  // 120° apart
      EXPECT_LT(wrapped(own - same).cwiseAbs().maxCoeff(), 1e-12);    // round-off of the closed form
    }
    const Eigen::Vector3d& odd = ik.legs[0].k.theta;
    const Eigen::Vector3d& even = ik.legs[1].k.theta;
    EXPECT_NEAR(std::remainder(odd[0] + even[0] - M_PI, 2 * M_PI), 0.0, 1e-12);
    EXPECT_NEAR(odd[1], -even[1], 1e-12);
    EXPECT_NEAR(odd[2], even[2], 1e-12);
    // Mode A: cranks outward (U centres outside the base circle); mode B inward (rus6.md §5.3).
    for (int i = 0; i < kLegs; ++i) {
      const double radius = ik.legs[i].k.B.head<2>().norm();
      if (mode == AssemblyMode::A) EXPECT_GT(radius, 0.15);
      else EXPECT_LT(radius, 0.15);
    }
  }
}

TEST(Rus6IkSymmetry, RotatingThePoseBy120DegreesShiftsTheLegsByTwo) {
  const Model model = makeModel();
  const Eigen::Matrix3d R = Rz(2 * M_PI / 3);
  for (AssemblyMode mode : kModes)
    for (double t : {1.3, 4.5, 8.2}) {
      const PlatformMotion m = platformMotion(thesisTrajectory().at(t));
      PlatformMotion turned = m;
      turned.r = R * m.r;
      turned.Q = R * m.Q * R.transpose();
      turned.v = R * m.v;
      turned.omega = R * m.omega;
      turned.a = R * m.a;
      turned.alpha = R * m.alpha;
      IkSolution a, b;
      inverseKinematics(model, m, assemblyBranch(mode), IkLevel::acceleration, a);
      inverseKinematics(model, turned, assemblyBranch(mode), IkLevel::acceleration, b);
      for (int level = 0; level < 3; ++level) {
        const Eigen::VectorXd x = jointVector(a, level), y = jointVector(b, level);
        for (int i = 0; i < kLegs; ++i) {
          const Eigen::VectorXd d = y.segment<6>(6 * ((i + 2) % kLegs)) - x.segment<6>(6 * i);
          // Angles compared modulo 2π; round-off of rotating and re-solving.
          EXPECT_LT((level == 0 ? wrapped(d) : d).cwiseAbs().maxCoeff(), 1e-12) << "leg " << i + 1;
        }
      }
    }
}

// The thesis's quaternion algebra (rus6.md §3.1), written out independently of Eigen::Quaterniond.
using Quat = Eigen::Vector4d;  // (q0, q1, q2, q3)
Quat product(const Quat& p, const Quat& q) {
  return {p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3], p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2],
          p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1], p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0]};
}
Quat conjugate(const Quat& q) { return {q[0], -q[1], -q[2], -q[3]}; }
Eigen::Vector3d rho(const Quat& q, const Eigen::Vector3d& v) {
  return product(product(q, Quat(0, v.x(), v.y(), v.z())), conjugate(q)).tail<3>() / q.squaredNorm();
}
Quat elementary(int axis, double angle) {
  Quat q(std::cos(angle / 2), 0, 0, 0);
  q[1 + axis] = std::sin(angle / 2);
  return q;
}
Eigen::Matrix3d matrixOf(const Quat& q) {
  Eigen::Matrix3d R;
  for (int j = 0; j < 3; ++j) R.col(j) = rho(q, Eigen::Vector3d::Unit(j));
  return R;
}

TEST(Rus6IkQuaternions, ThesisChainsEqualTheMatrixChains) {
  const Model model = makeModel();
  for (AssemblyMode mode : kModes)
    for (double t : {0.0, 2.5, 7.0, 10.0}) {
      const IkSolution ik = solveTrajectory(model, t, mode, IkLevel::position);
      const Vector6d pose = thesisTrajectory().at(t).position;
      for (int i = 0; i < kLegs; ++i) {
        const LegGeometry& g = model.parameters().legs[i];
        const Eigen::Vector3d& th = ik.legs[i].k.theta;
        const Quat q8 = product(product(product(product(elementary(2, g.delta2), elementary(2, g.delta4)),
                                                elementary(0, th[0])),
                                        elementary(0, th[1])),
                                elementary(2, th[2]));
        // Unit quaternions and rotation matrices of O(1): round-off only.
        EXPECT_LT((matrixOf(q8) - ik.legs[i].k.Q8).cwiseAbs().maxCoeff(), 1e-14);
        const Quat q13 = product(product(product(elementary(2, pose[3]), elementary(1, pose[4])), elementary(2, pose[5])),
                                 elementary(2, g.delta13));
        EXPECT_LT((matrixOf(q13) - ik.platform.Q * Rz(g.delta13)).cwiseAbs().maxCoeff(), 1e-14);
      }
    }
}

template <class E, class F>
E caught(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e;
  }
  ADD_FAILURE() << "expected exception not thrown";
  return E("", {});
}

TEST(Rus6IkErrors, OutOfReachListsEveryLeg) {
  const Model model = makeModel();
  PlatformMotion m = home();
  m.r.z() = 0.5;  // every |S − A| > d6 + d9
  IkSolution ik;
  const auto e = caught<UnreachableLegsError>(
      [&] { inverseKinematics(model, m, assemblyBranch(AssemblyMode::A), IkLevel::position, ik); });
  EXPECT_EQ(e.legs(), (std::vector<int>{1, 2, 3, 4, 5, 6}));
  const std::string why = e.what();
  for (int i = 1; i <= kLegs; ++i)
    EXPECT_NE(why.find("leg " + std::to_string(i) + ": S_" + std::to_string(i) + " out of reach of crank+rod"),
              std::string::npos)
        << why;
}

TEST(Rus6IkErrors, BoundarySphereIsACrankDeadCentre) {
  const Model model = makeModel();
  const int i = 2;  // leg 3
  const LegConstants& c = model.leg(i);
  const Eigen::Vector3d S = c.A + (c.d6 + c.d9) * c.Q4 * Eigen::Vector3d(0, std::cos(0.7), std::sin(0.7));
  LegSolution leg;
  solveLegPosition(model, i, S, +1, leg);  // position still returned ...
  EXPECT_TRUE(leg.deadCentre);
  EXPECT_NEAR(leg.k.theta[0], 0.7, 1e-6);  // acos near 1 loses half the digits: 1e-6 rad
  const auto e = caught<SingularLegsError>([&] { solveLegVelocity(model, i, Eigen::Vector3d(0, 0, 1e-3), leg); });
  EXPECT_EQ(e.legs(), std::vector<int>{3});
  EXPECT_NE(std::string(e.what()).find("leg 3: crank dead-centre"), std::string::npos) << e.what();
}

TEST(Rus6IkErrors, RodParallelToTheRAxisIsAUJointSingularity) {
  const Model model = makeModel();
  const int i = 4;  // leg 5
  const LegConstants& c = model.leg(i);
  const Eigen::Vector3d B = c.A + c.d6 * c.Q4 * Eigen::Vector3d(0, std::cos(0.4), std::sin(0.4));
  for (int sigma : {+1, -1}) {
    LegSolution leg;
    const auto e = caught<SingularLegsError>([&] { solveLegPosition(model, i, B + c.d9 * c.x4, sigma, leg); });
    EXPECT_EQ(e.legs(), std::vector<int>{5});
    EXPECT_NE(std::string(e.what()).find("leg 5: U joint singular, rod parallel to R axis"), std::string::npos)
        << e.what();
  }
}

// A parallel singularity: turn the home platform about z until det J_x changes sign, then bisect.
TEST(Rus6IkErrors, ConstructedParallelSingularityIsReportedByInverseDynamics) {
  const Model model = makeModel();
  auto solveAt = [&](double psi, IkSolution& ik) {
    PlatformMotion m = home();
    m.Q = Rz(psi);
    inverseKinematics(model, m, assemblyBranch(AssemblyMode::A), IkLevel::acceleration, ik);
  };
  auto determinant = [&](double psi) {
    IkSolution ik;
    solveAt(psi, ik);
    Eigen::Matrix<double, 6, 6> Jx;
    for (int i = 0; i < kLegs; ++i) {
      const Eigen::Vector3d bHat = ik.legs[i].k.b.normalized(), r = ik.legs[i].k.S - ik.platform.r;
      Jx.row(i) << bHat.transpose(), r.cross(bHat).transpose();
    }
    return Jx.determinant();
  };
  double lo = 0, hi = 0;
  for (double psi = 0.01; psi < 2.5; psi += 0.01)
    if (determinant(psi) * determinant(0) < 0) {
      lo = psi - 0.01;
      hi = psi;
      break;
    }
  ASSERT_GT(hi, 0.0) << "no sign change of det J_x found for a yaw in (0, 2.5) rad";
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (determinant(mid) * determinant(lo) > 0 ? lo : hi) = mid;
  }
  IkSolution ik;
  solveAt(lo, ik);
  EXPECT_LT(parallelSingularityMeasure(ik), model.parameters().eps.epsII);
  DynamicsResult r;
  try {
    inverseDynamics(model, ik, {}, r);
    ADD_FAILURE() << "parallel singularity not reported";
  } catch (const mechsim::core::SingularityError& e) {
    EXPECT_NE(std::string(e.what()).find("parallel singularity: rod lines dependent"), std::string::npos) << e.what();
  }
}

TEST(Rus6IkErrors, NonFiniteInputIsInvalid) {
  const Model model = makeModel();
  Vector6d pose = thesisStartPose();
  pose[4] = NAN;
  EXPECT_THROW(platformMotionFromZyz(pose, Vector6d::Zero(), Vector6d::Zero()), mechsim::core::InvalidInputError);
  PlatformMotion m = home();
  m.omega.x() = INFINITY;
  IkSolution ik;
  EXPECT_THROW(inverseKinematics(model, m, assemblyBranch(AssemblyMode::A), IkLevel::velocity, ik),
               mechsim::core::InvalidInputError);
}

}  // namespace

namespace {

using namespace mechsim::rus6;
using namespace mechsim::rus6::test;

TEST(Rus6JointSpace, ForwardKinematicsThroughALegChainInvertsTheIk) {
  const Model model = makeModel();
  for (AssemblyMode mode : kModes)
    for (double t : {0.0, 1.7, 4.5, 9.2}) {
      const IkSolution ik = solveTrajectory(model, t, mode);
      const PlatformMotion m = platformFromJoints(model, jointVector(ik, 0), jointVector(ik, 1), jointVector(ik, 2));
      const PlatformMotion& e = ik.platform;
      // A round trip through closed forms: round-off only.
      EXPECT_LT((m.r - e.r).norm(), 1e-12);
      EXPECT_LT((m.Q - e.Q).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((m.v - e.v).norm(), 1e-12);
      EXPECT_LT((m.omega - e.omega).norm(), 1e-12);
      EXPECT_LT((m.a - e.a).norm(), 1e-12);
      EXPECT_LT((m.alpha - e.alpha).norm(), 1e-12);
      EXPECT_EQ(branchOfJoints(model, jointVector(ik, 0)), assemblyBranch(mode));
      if (t > 0) {  // away from the Z-Y-Z lock at the start pose
        const auto point = thesisTrajectory().at(t);
        const TaskVectors task = taskFromPlatform(m, IkLevel::acceleration);
        EXPECT_LT((task.pose - point.position).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_LT((task.rates - point.velocity).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_LT((task.accelerations - point.acceleration).cwiseAbs().maxCoeff(), 1e-12);
      }
    }
  // At the start pose (θ = 0) the lock convention φ := 0 holds.
  const TaskVectors home = taskFromPlatform(solveTrajectory(model, 0.0, AssemblyMode::A).platform, IkLevel::velocity);
  EXPECT_TRUE(home.gimbalLock);
  EXPECT_EQ(home.pose.tail<3>(), Eigen::Vector3d::Zero());
}

}  // namespace
