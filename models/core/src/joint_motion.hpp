#pragma once
// Joint-space pieces shared by the body-frame algorithms (rnea, aba): the motion subspace S of each
// joint type applied to joint rates and its transpose applied to forces, all in body coordinates.
// Revolute: S = [a; 0] (the axis is the same in joint and body frame), a = e_Axis when the joint
// transform is specialised for a coordinate axis (spatial_transform.hpp). Free flyer (root only):
// v = (ω, ṗ) in world coordinates, so S = diag(E, E) with E = Rᵀ.
#include "mechsim/core/kinematic_tree.hpp"

// The algorithms run one small kernel per body, compiled per joint axis (withAxis). Kept out of
// line, each kernel has its own inlining budget, so the compiler inlines the spatial products into
// it instead of giving up on one large function with every axis' copy.
#define MECHSIM_BODY_KERNEL [[gnu::noinline]]

namespace mechsim::core::detail {

// S x for the joint rates (or accelerations) x of body i.
template <int Axis>
Vector6d motionSubspaceTimes(const KinematicTree& model, int i, const SpatialTransform& X, const Eigen::VectorXd& x) {
  const TreeBody& b = model.body(i);
  Vector6d m = Vector6d::Zero();
  switch (b.joint) {
    case JointType::revolute:
      if constexpr (Axis >= 0)
        m[Axis] = x[b.vIndex];
      else
        m.head<3>() = b.axis * x[b.vIndex];
      break;
    case JointType::freeFlyer:
      m.head<3>().noalias() = X.E * x.segment<3>(b.vIndex);
      m.tail<3>().noalias() = X.E * x.segment<3>(b.vIndex + 3);
      break;
    case JointType::fixed: break;
  }
  return m;
}

// Velocity product c = v × S q̇ + Ṡ q̇ of body i with velocity v and joint velocity vJ = S q̇. The
// free flyer's Ṡ q̇ = [0; E (ṗ × ω)] (its v × vJ is zero: the root's v is vJ).
template <int Axis>
Vector6d velocityProduct(const KinematicTree& model, int i, const SpatialTransform& X, const Vector6d& v,
                         const Vector6d& vJ, const Eigen::VectorXd& qd) {
  const TreeBody& b = model.body(i);
  Vector6d c = Vector6d::Zero();
  switch (b.joint) {
    case JointType::revolute:
      if constexpr (Axis >= 0) {
        // x × e_Axis q̇ = q̇ (x_j e_i − x_i e_j) with (i, j) the axes that follow.
        constexpr int ii = (Axis + 1) % 3, jj = (Axis + 2) % 3;
        const double w = vJ[Axis];
        c[ii] = w * v[jj];
        c[jj] = -w * v[ii];
        c[3 + ii] = w * v[3 + jj];
        c[3 + jj] = -w * v[3 + ii];
      } else {
        const Eigen::Vector3d w = vJ.head<3>();
        c.head<3>() = cross(v.head<3>(), w);
        c.tail<3>() = cross(v.tail<3>(), w);
      }
      break;
    case JointType::freeFlyer:
      c.tail<3>().noalias() = X.E * qd.segment<3>(b.vIndex + 3).cross(qd.segment<3>(b.vIndex));
      break;
    case JointType::fixed: break;
  }
  return c;
}

// Sᵀ f into body i's coordinates of out (its rows vIndex …).
template <int Axis>
void motionSubspaceTransposeTimes(const KinematicTree& model, int i, const SpatialTransform& X, const Vector6d& f,
                                  Eigen::VectorXd& out) {
  const TreeBody& b = model.body(i);
  switch (b.joint) {
    case JointType::revolute:
      if constexpr (Axis >= 0)
        out[b.vIndex] = f[Axis];
      else
        out[b.vIndex] = b.axis.dot(f.head<3>());
      break;
    case JointType::freeFlyer:
      out.segment<3>(b.vIndex).noalias() = X.E.transpose() * f.head<3>();
      out.segment<3>(b.vIndex + 3).noalias() = X.E.transpose() * f.tail<3>();
      break;
    case JointType::fixed: break;
  }
}

// An external force given about O in world coordinates (spatial.hpp), in body k's coordinates
// about its origin; needs the world pose (data.R, data.p).
inline Vector6d worldForceInBody(const TreeData& d, std::size_t k, const Vector6d& f) {
  return SpatialTransform{d.R[k].transpose(), d.p[k]}.applyForce(f);
}

}  // namespace mechsim::core::detail
