#include "mechsim/rrrur3/errors.hpp"

#include <sstream>

namespace mechsim::rrrur3 {

std::string describe(const char* kind, const ChainFailure& f, const std::string& reason) {
  std::ostringstream os;
  os.precision(12);
  os << kind << ": chain " << f.chain;
  if (f.code >= 0) os << " (branch code " << f.code << ")";
  os << ": " << f.quantity << " = " << f.value << ", " << reason;
  return os.str();
}

OrientationSingular::OrientationSingular(ChainFailure f)
    : core::SingularityError(describe("OrientationSingular", f,
                                      "platform normal parallel to the base axis k4 (theta54 and B undefined)")),
      failure(std::move(f)) {}

UnreachableUPlane::UnreachableUPlane(ChainFailure f)
    : core::UnreachableError(describe("UnreachableUPlane", f,
                                      "the 3R plane is farther than h1312 from o1413 (|s_U| > 1): no theta1211")),
      failure(std::move(f)) {}

UnreachableReach::UnreachableReach(ChainFailure f)
    : core::UnreachableError(describe("UnreachableReach", f,
                                      "|oU - o76| outside the reach of links 2 and 3 (|c98| > 1)")),
      failure(std::move(f)) {}

SerialSingular::SerialSingular(ChainFailure f)
    : core::SingularityError(describe("SerialSingular", f, "type-I (serial) singularity, det J_i = 0")),
      failure(std::move(f)) {}

namespace {
std::string parallelMessage(const std::string& what, double rcond) {
  std::ostringstream os;
  os << "ParallelSingular: " << what << ": type-II singularity (reciprocal condition " << rcond << ")";
  return os.str();
}
}  // namespace

ParallelSingular::ParallelSingular(const std::string& what, double rc)
    : core::SingularityError(parallelMessage(what, rc)), rcond(rc) {}

BranchSwitch::BranchSwitch(int c, int o, int n)
    : core::ModelError("BranchSwitch: chain " + std::to_string(c) + " changed branch code from " +
                       std::to_string(o) + " to " + std::to_string(n) + " (the path crossed a serial singularity)"),
      chain(c),
      oldCode(o),
      newCode(n) {}

}  // namespace mechsim::rrrur3
