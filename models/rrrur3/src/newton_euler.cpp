#include "mechsim/rrrur3/newton_euler.hpp"

#include "mechsim/core/rotations.hpp"
#include "mechsim/rrrur3/errors.hpp"
#include "mechsim/rrrur3/reduced_statics.hpp"

namespace mechsim::rrrur3 {

namespace {

// Q(R, r) = [[R, 0], [skew(r) R, R]]: a wrench in frame j (moment about origin j) expressed in
// frame i about origin i; R = R_j^i, r = origin j in frame i (rrrur3.md §6.1).
Matrix6d Q(const Eigen::Matrix3d& R, const Eigen::Vector3d& r) {
  Matrix6d m = Matrix6d::Zero();
  m.topLeftCorner<3, 3>() = R;
  m.bottomLeftCorner<3, 3>() = core::skew(r) * R;
  m.bottomRightCorner<3, 3>() = R;
  return m;
}

// A world wrench about a body's CoG, expressed in body frame f about its origin: Q(R_fᵀ, r_G).
Vector6d toBodyFrame(const Eigen::Matrix3d& Rf, const Eigen::Vector3d& cogInFrame, const core::Wrench& w) {
  Vector6d world;
  world << w.force, w.moment;
  return Q(Rf.transpose(), cogInFrame) * world;
}

// Components each reaction carries (indices into [Fx Fy Fz Mx My Mz]).
constexpr int kF01[5] = {0, 1, 2, 3, 4};
constexpr int kF12[5] = {0, 1, 2, 4, 5};  // also F23
constexpr int kF34[4] = {0, 1, 2, 4};
constexpr int kF45[5] = {0, 1, 2, 3, 4};

template <int N, class Matrix>
void place(Matrix& A, int row, int col, const Matrix6d& map, const int (&components)[N], double sign) {
  for (int k = 0; k < N; ++k) A.template block<6, 1>(row, col + k) += sign * map.col(components[k]);
}

template <int N>
Vector6d expand(const NewtonEulerVector& x, int start, const int (&components)[N]) {
  Vector6d w = Vector6d::Zero();
  for (int k = 0; k < N; ++k) w[components[k]] = x[start + k];
  return w;
}

}  // namespace

Vector6d NewtonEulerSolution::F01(int i) const { return expand(x, ne::F01(i), kF01); }
Vector6d NewtonEulerSolution::F12(int i) const { return expand(x, ne::F12(i), kF12); }
Vector6d NewtonEulerSolution::F23(int i) const { return expand(x, ne::F23(i), kF12); }
Vector6d NewtonEulerSolution::F34(int i) const { return expand(x, ne::F34(i), kF34); }
Vector6d NewtonEulerSolution::F45(int i) const { return expand(x, ne::F45(i), kF45); }

const std::vector<std::string>& NewtonEulerSolution::reactionNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;  // rrrur3.md §6.3 order, e.g. chain1.F01x ... chain1.M01y, chain2.F01x, ...
    for (const auto& [joint, comps] : std::initializer_list<std::pair<const char*, std::vector<const char*>>>{
             {"01", {"Fx", "Fy", "Fz", "Mx", "My"}},
             {"12", {"Fx", "Fy", "Fz", "My", "Mz"}},
             {"23", {"Fx", "Fy", "Fz", "My", "Mz"}},
             {"34", {"Fx", "Fy", "Fz", "My"}},
             {"45", {"Fx", "Fy", "Fz", "Mx", "My"}}})
      for (int i = 1; i <= kChains; ++i)
        for (const char* c : comps)
          n.push_back("chain" + std::to_string(i) + "." + std::string(c).substr(0, 1) + joint + c[1]);
    return n;
  }();
  return names;
}

namespace {

bool sameFrames(const ChainFrames& a, const ChainFrames& b) {
  return a.R5 == b.R5 && a.R7 == b.R7 && a.R9 == b.R9 && a.R11 == b.R11 && a.R12 == b.R12 && a.R14 == b.R14 &&
         a.R17 == b.R17 && a.O4 == b.O4 && a.O6 == b.O6 && a.O8 == b.O8 && a.O10 == b.O10 && a.O13 == b.O13 &&
         a.P == b.P && a.axis == b.axis && a.point == b.point;
}

// The geometry the matrix is built from (a model rebuilt at the same address must not reuse it).
bool sameMatrixGeometry(const ChainGeometry& a, const ChainGeometry& b) {
  return a.r57 == b.r57 && a.h87 == b.h87 && a.h109 == b.h109 && a.h1312 == b.h1312 && a.R17in14 == b.R17in14 &&
         a.r == b.r;
}

}  // namespace

bool NewtonEulerSolver::factored(const Model& model, const std::array<ChainFrames, kChains>& frames) const {
  if (!factoredValid_) return false;
  for (int i = 0; i < kChains; ++i)
    if (!sameFrames(frames[i], factoredFrames_[i]) || !sameMatrixGeometry(model.chain[i], factoredGeometry_[i]))
      return false;
  return true;
}

void NewtonEulerSolver::factor(const Model& model, const std::array<ChainFrames, kChains>& frames) {
  A_.setZero();
  Vector6d eM = Vector6d::Zero();
  eM[3] = 1.0;  // unit moment about the local x axis (the actuator axis)
  for (int i = 0; i < kChains; ++i) {
    const ChainGeometry& g = model.chain[i];
    const ChainFrames& f = frames[i];
    // Joint angles from the frames (R_7^5 = Rx(θ76) etc.), so the blocks use exactly the FK state.
    const Eigen::Matrix3d R75 = f.R5.transpose() * f.R7, R97 = f.R7.transpose() * f.R9;
    const Eigen::Matrix3d R119 = f.R9.transpose() * f.R11, R1112 = f.R12.transpose() * f.R11;
    const Eigen::Matrix3d R1412 = f.R12.transpose() * f.R14;
    const Matrix6d Q75 = Q(R75, g.r57), Q97 = Q(R97, Eigen::Vector3d(0.0, g.h87, 0.0));
    const Matrix6d Q119 = Q(R119, Eigen::Vector3d(0.0, g.h109, 0.0));
    const Matrix6d Q1112 = Q(R1112, Eigen::Vector3d::Zero());
    const Matrix6d Q1412 = Q(R1412, Eigen::Vector3d(0.0, g.h1312, 0.0));
    const int row1 = 6 * i, row2 = 6 * (3 + i), row3 = 6 * (6 + i), row4 = 6 * (9 + i), row5 = 72;
    // Body 1 (frame 5): −T12 Q75 e_M + F01 − Q75 F12 = Q_G1 D1.
    A_.block<6, 1>(row1, ne::T12(i)) = -Q75 * eM;
    place(A_, row1, ne::F01(i), Matrix6d::Identity(), kF01, 1.0);
    place(A_, row1, ne::F12(i), Q75, kF12, -1.0);
    // Body 2 (frame 7): T12 e_M + T23 Q97 e_M + F12 − Q97 F23 = Q_G2 D2.
    A_.block<6, 1>(row2, ne::T12(i)) = eM;
    A_.block<6, 1>(row2, ne::T23(i)) = Q97 * eM;
    place(A_, row2, ne::F12(i), Matrix6d::Identity(), kF12, 1.0);
    place(A_, row2, ne::F23(i), Q97, kF12, -1.0);
    // Body 3 (frame 9): −T23 e_M + F23 − Q119 F34 = Q_G3 D3.
    A_.block<6, 1>(row3, ne::T23(i)) = -eM;
    place(A_, row3, ne::F23(i), Matrix6d::Identity(), kF12, 1.0);
    place(A_, row3, ne::F34(i), Q119, kF34, -1.0);
    // Body 4 (frame 12): Q(Rz(−θ1211), 0) F34 − Q(Rz(θ1413), (0, h1312, 0)) F45 = Q_G4 D4.
    place(A_, row4, ne::F34(i), Q1112, kF34, 1.0);
    place(A_, row4, ne::F45(i), Q1412, kF45, -1.0);
    // Body 5 (frame 17): Σ_i Q(R_14i^17, r_i) F45_i + F_e^17 = Q_G5 D5.
    place(A_, row5, ne::F45(i), Q(g.R17in14.transpose(), g.r), kF45, 1.0);
  }
  factoredValid_ = false;  // until the checks below pass
  // Type-II check on the well-scaled reduced matrix (rrrur3.md §5.5); the 78×78 mixes units, so its own
  // estimate only guards against an exactly zero pivot.
  reducedMatrix(frames, reduced_);
  reducedLu_.compute(reduced_);
  if (const double rc = reducedLu_.rcond(); !(rc >= kParallelRcond)) throw ParallelSingular("78x78 Newton-Euler statics", rc);
  lu_.compute(A_);
  if (!(lu_.matrixLU().diagonal().cwiseAbs().minCoeff() > 0.0)) throw ParallelSingular("78x78 Newton-Euler statics", 0.0);
  factoredValid_ = true;
  factoredFrames_ = frames;
  for (int i = 0; i < kChains; ++i) factoredGeometry_[i] = model.chain[i];
  ++factorizations_;
}

const NewtonEulerSolution& NewtonEulerSolver::solve(const Model& model, const MechanismLoads& loads) {
  if (!factored(model, loads.frames)) factor(model, loads.frames);
  for (int i = 0; i < kChains; ++i) {
    const ChainGeometry& g = model.chain[i];
    const ChainFrames& f = loads.frames[i];
    const int rows[kLinks] = {6 * i, 6 * (3 + i), 6 * (6 + i), 6 * (9 + i)};
    for (int b = 0; b < kLinks; ++b)
      b_.segment<6>(rows[b]) = toBodyFrame(f.linkRotation(b), g.links[b].centerOfMass, loads.links[i][b].dAlembert);
  }
  const Eigen::Matrix3d& R17 = loads.frames[0].R17;
  const core::Wrench& fe = loads.externalAtP;
  b_.segment<6>(72) = toBodyFrame(R17, model.platform.centerOfMass, loads.platform.dAlembert) -
                      (Vector6d() << R17.transpose() * fe.force, R17.transpose() * fe.moment).finished();
  solution_.x = lu_.solve(b_);
  for (int i = 0; i < kChains; ++i) {
    solution_.tau[2 * i] = solution_.x[ne::T12(i)];
    solution_.tau[2 * i + 1] = -solution_.x[ne::T23(i)];
  }
  return solution_;
}

}  // namespace mechsim::rrrur3
