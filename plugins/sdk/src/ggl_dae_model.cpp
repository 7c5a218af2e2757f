#include "mechsim/sdk/ggl_dae_model.hpp"

#include <limits>
#include <string>

#include "mechsim/core/error.hpp"
#include "mechsim/sdk/guard.hpp"

namespace mechsim::sdk {

using mechsim::Outcome;

namespace {

// Thrown inside guardOutcome, which puts the call's name in front.
void requireSize(const char* what, const Eigen::VectorXd& x, Eigen::Index n) {
  if (x.size() != n)
    throw core::InvalidInputError(std::string(what) + " has " + std::to_string(x.size()) + " entries, expected " +
                                  std::to_string(n));
}

}  // namespace

GglDaeModel::GglDaeModel(const mechsim::core::ConstrainedSystem& system, GglDaeOptions options)
    : system_(system), ggl_(system), options_(options) {
  if (!(options_.driftMultiplierScale > 0.0))
    throw core::InvalidInputError("GglDaeOptions::driftMultiplierScale must be positive, got " +
                                  std::to_string(options_.driftMultiplierScale));
}

Outcome GglDaeModel::checkSize(const char* call, const char* what, const Eigen::VectorXd& x, int n) const {
  return guardOutcome(call, [&] { requireSize(what, x, n); });
}

const Eigen::VectorXd& GglDaeModel::unscaled(const Eigen::VectorXd& y) const {
  if (options_.driftMultiplierScale == 1.0) return y;
  const int nc = system_.constraintSize();
  unscaled_ = y;
  unscaled_.tail(nc) /= options_.driftMultiplierScale;  // μ is the last block of y
  return unscaled_;
}

void GglDaeModel::systemState(const mechsim::JointState& joints, Eigen::VectorXd& q, Eigen::VectorXd& v) const {
  requireSize("q", joints.q, system_.positionSize());
  requireSize("v", joints.v, system_.velocitySize());
  q = joints.q;
  v = joints.v;
}

void GglDaeModel::jointStateOf(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& vdot,
                               mechsim::JointState& joints) const {
  joints.q = q;
  joints.v = v;
  joints.a = vdot;
}

Outcome GglDaeModel::residual(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, const Eigen::VectorXd& u,
                              Eigen::VectorXd& r) const noexcept {
  for (auto check : {checkSize("residual", "y", y, size()), checkSize("residual", "y'", yp, size()),
                     checkSize("residual", "u", u, inputSize())})
    if (!check) return check;
  return guardOutcome("residual", [&] {
    r.resize(size());
    ggl_.residual(t, unscaled(y), yp, u, r);
  });
}

Outcome GglDaeModel::consistentInitialValues(const mechsim::JointState& joints, const Eigen::VectorXd& u,
                                             Eigen::VectorXd& y, Eigen::VectorXd& yp) const noexcept {
  if (Outcome check = checkSize("consistentInitialValues", "u", u, inputSize()); !check) return check;
  return guardOutcome("consistentInitialValues", [&] {
    Eigen::VectorXd q, v;
    systemState(joints, q, v);
    anchorAt(joints);
    ggl_.consistentValues(0.0, q, v, u, y, yp);
    y.tail(system_.constraintSize()) *= options_.driftMultiplierScale;
  });
}

Outcome GglDaeModel::jointState(const Eigen::VectorXd& y, const Eigen::VectorXd& yp,
                                mechsim::JointState& joints) const noexcept {
  for (auto check : {checkSize("jointState", "y", y, size()), checkSize("jointState", "y'", yp, size())})
    if (!check) return check;
  const int nq = system_.positionSize(), nv = system_.velocitySize();
  return guardOutcome("jointState", [&] { jointStateOf(y.head(nq), y.segment(nq, nv), yp.segment(nq, nv), joints); });
}

double GglDaeModel::constraintResidual(const Eigen::VectorXd& y) const noexcept {
  try {
    return ggl_.constraintResidual(y);  // reads q and v only: the scale of μ does not matter
  } catch (...) {
    return std::numeric_limits<double>::quiet_NaN();  // a NaN residual fails every monitor
  }
}

double GglDaeModel::energy(const Eigen::VectorXd& y) const noexcept {
  try {
    return ggl_.energy(y);
  } catch (...) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace mechsim::sdk
