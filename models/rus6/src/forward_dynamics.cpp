#include "mechsim/rus6/forward_dynamics.hpp"

#include <Eigen/Geometry>

#include "mechsim/core/rotations.hpp"

namespace mechsim::rus6 {

namespace {

constexpr int kP = ForwardDynamicsSystem::kPlatform, kQ = ForwardDynamicsSystem::kQuaternion;

Eigen::Matrix3d rotation(core::ConstVectorRef q) {
  return core::fromWxyz(q.segment<4>(kQ)).normalized().toRotationMatrix();
}

Eigen::Vector3d legSegment(core::ConstVectorRef x, int i) { return x.segment<3>(3 * i); }

}  // namespace

ForwardDynamicsSystem::ForwardDynamicsSystem(const Model& model, ToolLoad load) : model_(model), load_(load) {
  requirePhysicalInertias(model.parameters());
}

void ForwardDynamicsSystem::positionRate(core::ConstVectorRef q, core::ConstVectorRef v, core::VectorRef qdot) const {
  qdot.head<kP + 3>() = v.head<kP + 3>();
  const Eigen::Vector4d quat = q.segment<4>(kQ);
  qdot.segment<4>(kQ) = 0.5 * core::quaternionRateMatrixBody(quat) * v.segment<3>(kQ) +
                        kNormStabilization * (1.0 - quat.squaredNorm()) * quat;
}

void ForwardDynamicsSystem::constraints(core::ConstVectorRef q, core::VectorRef phi) const {
  const Eigen::Matrix3d Qp = rotation(q);
  LegKinematics k;
  for (int i = 0; i < kLegs; ++i) {
    setLegPosition(model_, i, legSegment(q, i), k);
    phi.segment<3>(3 * i) = q.segment<3>(kP) + Qp * model_.leg(i).s - k.S;
  }
}

void ForwardDynamicsSystem::constraintJacobians(core::ConstVectorRef q, Eigen::MatrixXd& phiQ,
                                                Eigen::MatrixXd& J) const {
  phiQ.setZero(kConstraints, kPositions);
  J.setZero(kConstraints, kVelocities);
  const Eigen::Vector4d quat = q.segment<4>(kQ);
  const Eigen::Matrix3d Qp = rotation(q);
  // ∂(R(q̂) s)/∂q = −2 [R s]× W(q) / ‖q‖², W = [−q_v | q0 I + [q_v]×] (ω = 2 W q̇ for unit q).
  Eigen::Matrix<double, 3, 4> W;
  W.col(0) = -quat.tail<3>();
  W.rightCols<3>() = quat[0] * Eigen::Matrix3d::Identity() + core::skew(quat.tail<3>());
  W *= 2.0 / quat.squaredNorm();
  LegKinematics k;
  for (int i = 0; i < kLegs; ++i) {
    setLegPosition(model_, i, legSegment(q, i), k);
    const Eigen::Vector3d rs = Qp * model_.leg(i).s;
    phiQ.block<3, 3>(3 * i, 3 * i) = -k.J;
    phiQ.block<3, 3>(3 * i, kP).setIdentity();
    phiQ.block<3, 4>(3 * i, kQ) = -core::skew(rs) * W;
    J.block<3, 3>(3 * i, 3 * i) = -k.J;
    J.block<3, 3>(3 * i, kP).setIdentity();
    J.block<3, 3>(3 * i, kQ) = -Qp * core::skew(model_.leg(i).s);
  }
}

void ForwardDynamicsSystem::motionResidual(double, core::ConstVectorRef q, core::ConstVectorRef v,
                                           core::ConstVectorRef vdot, core::ConstVectorRef u,
                                           core::VectorRef r) const {
  LegKinematics k;
  for (int i = 0; i < kLegs; ++i) {
    setLegPosition(model_, i, legSegment(q, i), k);
    setLegVelocity(legSegment(v, i), k);
    setLegAcceleration(legSegment(vdot, i), k);
    r.segment<3>(3 * i) = legInertialForces(model_, k).Qstar;
    r[3 * i] -= u[i];
  }
  const PlatformMotion m = platformMotion(q, v, vdot);
  const core::Wrench w = platformRequiredWrench(model_, m, load_);
  r.segment<3>(kP) = w.force;
  r.segment<3>(kQ) = m.Q.transpose() * w.moment;  // body components, as ω_b
}

void ForwardDynamicsSystem::massMatrix(core::ConstVectorRef q, Eigen::MatrixXd& M) const {
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(kVelocities), u = Eigen::VectorXd::Zero(kInputs);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(kVelocities), bias(kVelocities), column(kVelocities);
  motionResidual(0.0, q, v, a, u, bias);
  M = Eigen::MatrixXd::Zero(kVelocities, kVelocities);
  for (int j = 0; j < 6; ++j) {
    a.setZero();
    a[kP + j] = 1.0;
    for (int i = 0; j < 3 && i < kLegs; ++i) a[3 * i + j] = 1.0;
    motionResidual(0.0, q, v, a, u, column);
    column -= bias;
    M.block<6, 1>(kP, kP + j) = column.segment<6>(kP);
    for (int i = 0; j < 3 && i < kLegs; ++i) M.block<3, 1>(3 * i, 3 * i + j) = column.segment<3>(3 * i);
  }
}

void ForwardDynamicsSystem::inputForces(double, core::ConstVectorRef, core::ConstVectorRef, core::ConstVectorRef u,
                                        core::VectorRef Bu) const {
  Bu.setZero();
  for (int i = 0; i < kLegs; ++i) Bu[3 * i] = u[i];
}

void ForwardDynamicsSystem::jacobianRateTimesVelocity(core::ConstVectorRef q, core::ConstVectorRef v,
                                                      core::VectorRef jdotV) const {
  const Eigen::Matrix3d Qp = rotation(q);
  const Eigen::Vector3d wb = v.segment<3>(kQ);
  LegKinematics k;
  for (int i = 0; i < kLegs; ++i) {
    setLegPosition(model_, i, legSegment(q, i), k);
    setLegVelocity(legSegment(v, i), k);
    jdotV.segment<3>(3 * i) = Qp * wb.cross(wb.cross(model_.leg(i).s)) - k.c;
  }
}

double ForwardDynamicsSystem::energy(core::ConstVectorRef q, core::ConstVectorRef v) const {
  Energy e = platformEnergy(model_, platformMotion(q, v, Eigen::Matrix<double, kVelocities, 1>::Zero()));
  LegKinematics k;
  for (int i = 0; i < kLegs; ++i) {
    setLegPosition(model_, i, legSegment(q, i), k);
    setLegVelocity(legSegment(v, i), k);
    e += legEnergy(model_, k);
  }
  return e.total();
}

void ForwardDynamicsSystem::pack(const IkSolution& ik, Eigen::VectorXd& q, Eigen::VectorXd& v, Eigen::VectorXd& vdot) {
  q.resize(kPositions);
  v.resize(kVelocities);
  vdot.resize(kVelocities);
  for (int i = 0; i < kLegs; ++i) {
    const LegKinematics& k = ik.legs[i].k;
    q.segment<3>(3 * i) = k.theta;
    v.segment<3>(3 * i) = ik.level >= IkLevel::velocity ? k.thetaDot : Eigen::Vector3d::Zero();
    vdot.segment<3>(3 * i) = ik.level >= IkLevel::acceleration ? k.thetaDdot : Eigen::Vector3d::Zero();
  }
  const PlatformMotion& m = ik.platform;
  Eigen::Vector4d quat = core::toWxyz(Eigen::Quaterniond(m.Q).normalized());
  if (quat[0] < 0) quat = -quat;
  q.segment<3>(kP) = m.r;
  q.segment<4>(kQ) = quat;
  v.segment<3>(kP) = m.v;
  v.segment<3>(kQ) = m.Q.transpose() * m.omega;
  vdot.segment<3>(kP) = m.a;
  vdot.segment<3>(kQ) = m.Q.transpose() * m.alpha;  // d(Qpᵀ ω)/dt = Qpᵀ α (ω × ω = 0)
  if (ik.level < IkLevel::velocity) v.tail<6>().setZero();
  if (ik.level < IkLevel::acceleration) vdot.tail<6>().setZero();
}

PlatformMotion ForwardDynamicsSystem::platformMotion(core::ConstVectorRef q, core::ConstVectorRef v,
                                                     core::ConstVectorRef vdot) {
  PlatformMotion m;
  m.r = q.segment<3>(kP);
  m.Q = rotation(q);
  m.v = v.segment<3>(kP);
  m.a = vdot.segment<3>(kP);
  m.omega = m.Q * v.segment<3>(kQ);
  m.alpha = m.Q * vdot.segment<3>(kQ);
  return m;
}

void ForwardDynamicsSystem::unpack(core::ConstVectorRef q, core::ConstVectorRef v, core::ConstVectorRef vdot,
                                   IkSolution& out) const {
  out.platform = platformMotion(q, v, vdot);
  out.level = IkLevel::acceleration;
  out.warnings.clear();
  for (int i = 0; i < kLegs; ++i) {
    LegSolution& leg = out.legs[i];
    setLegPosition(model_, i, legSegment(q, i), leg.k);
    setLegVelocity(legSegment(v, i), leg.k);
    setLegAcceleration(legSegment(vdot, i), leg.k);
    leg.sigma = branchSign(leg.k);
    leg.deadCentre = std::abs(leg.k.D) < model_.parameters().eps.epsD * model_.leg(i).d6 * model_.leg(i).d9;
    solveSJoint(model_, i, out.platform, IkLevel::acceleration, leg);
  }
}

double ForwardDynamicsSystem::inputPower(core::ConstVectorRef q, core::ConstVectorRef v, core::ConstVectorRef u) const {
  double power = toolPower(model_, platformMotion(q, v, Eigen::Matrix<double, kVelocities, 1>::Zero()), load_);
  for (int i = 0; i < kLegs; ++i) power += u[i] * v[3 * i];
  return power;
}

}  // namespace mechsim::rus6
