#include "mechsim/sdk/ggl_dae_model.hpp"

#include <limits>
#include <string>

#include "mechsim/sdk/guard.hpp"

namespace mechsim::sdk {

using mechsim::Outcome;

Outcome GglDaeModel::checkSize(const char* call, const char* what, const Eigen::VectorXd& x, int n) const {
  if (x.size() == n) return Outcome::success();
  return Outcome::failure(std::string(call) + ": " + what + " has " + std::to_string(x.size()) + " entries, expected " +
                          std::to_string(n));
}

Outcome GglDaeModel::residual(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, const Eigen::VectorXd& u,
                              Eigen::VectorXd& r) const noexcept {
  for (auto check : {checkSize("residual", "y", y, size()), checkSize("residual", "y'", yp, size()),
                     checkSize("residual", "u", u, inputSize())})
    if (!check) return check;
  return guardOutcome("residual", [&] {
    r.resize(size());
    ggl_.residual(t, y, yp, u, r);
  });
}

Outcome GglDaeModel::consistentInitialValues(const mechsim::JointState& joints, const Eigen::VectorXd& u,
                                             Eigen::VectorXd& y, Eigen::VectorXd& yp) const noexcept {
  for (auto check : {checkSize("consistentInitialValues", "q", joints.q, system_.positionSize()),
                     checkSize("consistentInitialValues", "v", joints.v, system_.velocitySize()),
                     checkSize("consistentInitialValues", "u", u, inputSize())})
    if (!check) return check;
  return guardOutcome("consistentInitialValues",
                                    [&] {
                                      anchorAt(joints);
                                      ggl_.consistentValues(0.0, joints.q, joints.v, u, y, yp);
                                    });
}

Outcome GglDaeModel::jointState(const Eigen::VectorXd& y, const Eigen::VectorXd& yp,
                                mechsim::JointState& joints) const noexcept {
  for (auto check : {checkSize("jointState", "y", y, size()), checkSize("jointState", "y'", yp, size())})
    if (!check) return check;
  const int nq = system_.positionSize(), nv = system_.velocitySize();
  return guardOutcome("jointState", [&] {
    joints.q = y.head(nq);
    joints.v = y.segment(nq, nv);
    joints.a = yp.segment(nq, nv);
  });
}

double GglDaeModel::constraintResidual(const Eigen::VectorXd& y) const noexcept {
  try {
    return ggl_.constraintResidual(y);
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
