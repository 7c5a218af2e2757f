#include "mechsim/core/tree_kinematics.hpp"

#include "mechsim/core/argument_checks.hpp"
#include "mechsim/core/joint_transforms.hpp"

namespace mechsim::core {

namespace {

enum class Level { position, velocity, acceleration };

void run(const KinematicTree& model, TreeData& d, const Eigen::VectorXd& q, const Eigen::VectorXd* v,
         const Eigen::VectorXd* a, Level level) {
  jointTransforms(model, d, q, true);  // R and p by the axis-specialised products of the body-frame kernels
  for (int i = 0; i < model.bodyCount(); ++i) {
    const TreeBody& b = model.body(i);
    const auto k = static_cast<std::size_t>(i);
    const bool root = b.parent < 0;
    const auto pk = static_cast<std::size_t>(root ? 0 : b.parent);
    switch (b.joint) {
      case JointType::revolute: {
        const Eigen::Vector3d axis = d.R[k] * b.axis;  // R_axis(q) leaves its own axis fixed
        d.S[k].col(0) << axis, d.p[k].cross(axis);
        break;
      }
      case JointType::fixed:
        break;
      case JointType::freeFlyer:
        d.S[k].setIdentity();
        d.S[k].bottomLeftCorner<3, 3>() = skew(d.p[k]);
        break;
    }
    d.com[k] = d.p[k] + d.R[k] * b.inertia.com;
    if (level == Level::position) continue;

    const Vector6d Vp = root ? Vector6d::Zero() : d.V[pk];
    const int n = model.jointDofs(i);
    Vector6d Sv = Vector6d::Zero();
    if (n == 1) Sv = d.S[k].col(0) * (*v)[b.vIndex];
    if (n == 6) Sv = d.S[k] * v->segment<6>(b.vIndex);
    d.V[k] = Vp + Sv;
    if (level == Level::velocity) continue;

    Vector6d Ap = root ? Vector6d::Zero() : d.A[pk];
    if (n == 1) Ap += d.S[k].col(0) * (*a)[b.vIndex] + motionCross(Vp, Sv);
    if (n == 6) {
      // S depends on the root position p: Ṡ v = [0; ṗ × ω].
      Ap += d.S[k] * a->segment<6>(b.vIndex);
      Ap.tail<3>() += v->segment<3>(b.vIndex + 3).cross(v->segment<3>(b.vIndex));
    }
    d.A[k] = Ap;
  }
}

}  // namespace

void forwardKinematics(const KinematicTree& model, TreeData& data, const Eigen::VectorXd& q) {
  checkTreeArguments("forwardKinematics", model, data, q, {});
  run(model, data, q, nullptr, nullptr, Level::position);
}

void forwardKinematics(const KinematicTree& model, TreeData& data, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& v) {
  checkTreeArguments("forwardKinematics", model, data, q, {{"v", &v}});
  run(model, data, q, &v, nullptr, Level::velocity);
}

void forwardKinematics(const KinematicTree& model, TreeData& data, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  checkTreeArguments("forwardKinematics", model, data, q, {{"v", &v}, {"a", &a}});
  run(model, data, q, &v, &a, Level::acceleration);
}

Vector6d pointVelocity(const TreeData& data, int body, const Eigen::Vector3d& point) {
  return velocityAtPoint(data.V[static_cast<std::size_t>(body)], point);
}

Vector6d pointAcceleration(const TreeData& data, int body, const Eigen::Vector3d& point) {
  const auto k = static_cast<std::size_t>(body);
  const Eigen::Vector3d w = data.V[k].head<3>();
  const Eigen::Vector3d vP = data.V[k].tail<3>() + w.cross(point);
  const Eigen::Vector3d alpha = data.A[k].head<3>();
  Vector6d r;
  r << alpha, data.A[k].tail<3>() + alpha.cross(point) + w.cross(vP);
  return r;
}

}  // namespace mechsim::core
