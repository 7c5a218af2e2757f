#include "mechsim/rus6/thesis_dynamics.hpp"

#include <cmath>

#include "mechsim/core/checked_solve.hpp"
#include "mechsim/core/rotations.hpp"

namespace mechsim::rus6 {

namespace {

using core::skew;
const Eigen::Vector3d e1 = Eigen::Vector3d::UnitX(), e2 = Eigen::Vector3d::UnitY(), e3 = Eigen::Vector3d::UnitZ();

// Column offsets inside a leg block.
constexpr int cF5 = 0, cM52 = 3, cM53 = 4, cT = 5, cF8 = 6, cM8 = 9, cF9 = 10;
// Row offsets inside a leg block.
constexpr int rCrankF = 0, rCrankM = 3, rRodF = 6, rRodM = 9;
constexpr int rPlatformF = 72, rPlatformM = 75;

// U moment axis in frames 5 and 8 (rus6.md §6.1 table).
void uAxisLocal(UMomentAxis axis, double theta7, double theta8, Eigen::Vector3d& u5, Eigen::Vector3d& u8) {
  const double c7 = std::cos(theta7), s7 = std::sin(theta7), c8 = std::cos(theta8), s8 = std::sin(theta8);
  if (axis == UMomentAxis::correct) {
    u5 = {0, c7, s7};
    u8 = {s8, c8, 0};
  } else {
    u5 = {-s8, c8 * c7, c8 * s7};
    u8 = e2;
  }
}

}  // namespace

ThesisDynamics::ThesisDynamics(UMomentAxis axis)
    : axis_(axis), A_(kSize, kSize), rhs_(kSize), x_(kSize) {}

void ThesisDynamics::assemble(const Model& model, const IkSolution& ik, const ToolLoad& load) {
  const Parameters& p = model.parameters();
  const PlatformMotion& m = ik.platform;
  A_.setZero();
  const Eigen::Matrix3d Qp = m.Q;
  const Eigen::Vector3d a3p = Qp.transpose() * e3;
  for (int i = 0; i < kLegs; ++i) {
    const LegKinematics& k = ik.legs[i].k;
    const LegGeometry& g = p.legs[i];
    const int c0 = kLegColumns * i, r0 = kLegRows * i;
    const double th5d = k.thetaDot[0], th5dd = k.thetaDdot[0];
    const Eigen::Matrix3d R78 = core::Rx(k.theta[1]) * core::Rz(k.theta[2]);  // frame 8 → 5 (3.11)
    const Eigen::Matrix3d Rp8 = Qp.transpose() * k.Q8;                        // frame 8 → p (3.29)
    Eigen::Vector3d u5, u8;
    uAxisLocal(axis_, k.theta[1], k.theta[2], u5, u8);
    const Eigen::Vector3d ra = -g.la * e2, rb = g.lb * e2, rc = -g.lc * e2, rd = g.ld * e2;
    const Eigen::Vector3d re = g.le * core::Rz(g.delta13) * e1;

    // (3.3) crank force, frame 5: f5 − R78 f8 = m2 a25 − w25.
    A_.block<3, 3>(r0 + rCrankF, c0 + cF5).setIdentity();
    A_.block<3, 3>(r0 + rCrankF, c0 + cF8) = -R78;
    const Eigen::Vector3d a25 = p.dG2 * Eigen::Vector3d(0, -th5d * th5d, th5dd);
    const Eigen::Vector3d w25 = -p.m2 * p.g * k.Q5.transpose() * e3;
    rhs_.segment<3>(r0 + rCrankF) = p.m2 * a25 - w25;
    // (3.4) crank moment about G2, frame 5.
    A_.block<3, 3>(r0 + rCrankM, c0 + cF5) = skew(ra);
    A_.block<3, 3>(r0 + rCrankM, c0 + cF8) = -skew(rb) * R78;
    A_.block<3, 1>(r0 + rCrankM, c0 + cM52) = e2;
    A_.block<3, 1>(r0 + rCrankM, c0 + cM53) = e3;
    A_.block<3, 1>(r0 + rCrankM, c0 + cT) = e1;
    A_.block<3, 1>(r0 + rCrankM, c0 + cM8) = -u5;
    const Eigen::Vector3d w5 = th5d * e1, al5 = th5dd * e1;
    rhs_.segment<3>(r0 + rCrankM) = p.I25 * al5 + w5.cross(p.I25 * w5);
    // (3.5) rod force, frame 8: f8 − f9 = m3 a38 − w38.
    A_.block<3, 3>(r0 + rRodF, c0 + cF8).setIdentity();
    A_.block<3, 3>(r0 + rRodF, c0 + cF9) = -Eigen::Matrix3d::Identity();
    const Eigen::Vector3d w8 = k.Q8.transpose() * k.omega3, al8 = k.Q8.transpose() * k.alpha3;
    const Eigen::Vector3d rG3 = p.dG3 * e2;
    const Eigen::Vector3d a38 = k.Q8.transpose() * k.Bddot + al8.cross(rG3) + w8.cross(w8.cross(rG3));
    const Eigen::Vector3d w38 = -p.m3 * p.g * k.Q8.transpose() * e3;
    rhs_.segment<3>(r0 + rRodF) = p.m3 * a38 - w38;
    // (3.6) rod moment about G3, frame 8.
    A_.block<3, 3>(r0 + rRodM, c0 + cF8) = skew(rc);
    A_.block<3, 3>(r0 + rRodM, c0 + cF9) = -skew(rd);
    A_.block<3, 1>(r0 + rRodM, c0 + cM8) = u8;
    rhs_.segment<3>(r0 + rRodM) = p.I38 * al8 + w8.cross(p.I38 * w8);
    // (3.7), (3.8): the rod forces on the platform, frame p.
    A_.block<3, 3>(rPlatformF, c0 + cF9) = Rp8;
    A_.block<3, 3>(rPlatformM, c0 + cF9) = skew(re) * Rp8;
  }
  const Eigen::Vector3d app = Qp.transpose() * m.a, wpp = Qp.transpose() * m.omega, alpp = Qp.transpose() * m.alpha;
  const Eigen::Vector3d acp = app + alpp.cross(p.lf) + wpp.cross(wpp.cross(p.lf));
  const Eigen::Matrix3d I = p.Ipp + p.Icp;
  rhs_.segment<3>(rPlatformF) = p.mp * app + p.mc * acp + (load.force + p.mp * p.g + p.mc * p.g) * a3p;
  rhs_.segment<3>(rPlatformM) = I * alpp + wpp.cross(I * wpp) + p.lf.cross(p.mc * acp) +
                                load.force * p.lt.cross(a3p) + p.mc * p.g * p.lf.cross(a3p) + load.moment * a3p;
}

void ThesisDynamics::solve(const Model& model, const IkSolution& ik, const ToolLoad& load, DynamicsResult& result) {
  assemble(model, ik, load);
  x_ = core::solveChecked(A_, rhs_, model.parameters().eps.epsII,
                          "rus6 78x78 inverse dynamics: parallel singularity: rod lines dependent");
  for (int i = 0; i < kLegs; ++i) {
    const LegKinematics& k = ik.legs[i].k;
    const auto leg = x_.segment<kLegColumns>(kLegColumns * i);
    LegReactions& r = result.legs[i];
    result.tau[i] = leg[cT];
    r.F5 = k.Q5 * leg.segment<3>(cF5);
    r.M5 = k.Q5 * Eigen::Vector3d(0, leg[cM52], leg[cM53]);
    r.F8 = k.Q8 * leg.segment<3>(cF8);
    r.M8 = leg[cM8] * uMomentAxis(k, axis_);
    r.F9 = k.Q8 * leg.segment<3>(cF9);
  }
}

}  // namespace mechsim::rus6
