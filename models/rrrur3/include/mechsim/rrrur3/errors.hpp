#pragma once
// The errors of rrrur3.md §5.5. Each names the chain (1..3), the failing quantity with its value and,
// where one was requested, the branch code; what() carries all of it as text.
#include <string>

#include "mechsim/core/error.hpp"

namespace mechsim::rrrur3 {

struct ChainFailure {
  int chain = 0;          // 1..3
  std::string quantity;   // e.g. "sin A", "s_U", "c98", "sin theta98"
  double value = 0.0;
  int code = -1;          // requested branch code, −1 if none
};

std::string describe(const char* kind, const ChainFailure& f, const std::string& reason);

// |sin A| < 1e-9: the platform normal is parallel to the chain's base axis k4.
class OrientationSingular : public core::SingularityError {
 public:
  explicit OrientationSingular(ChainFailure f);
  ChainFailure failure;
};

// |s_U| > 1: the 3R plane is farther than h1312 from o1413.
class UnreachableUPlane : public core::UnreachableError {
 public:
  explicit UnreachableUPlane(ChainFailure f);
  ChainFailure failure;
};

// |c98| > 1 for the requested (b_A, b_U): links 2 and 3 cannot span |oU − o76|.
class UnreachableReach : public core::UnreachableError {
 public:
  explicit UnreachableReach(ChainFailure f);
  ChainFailure failure;
};

// A factor of det J_i (sin θ98, cos θ1211, sin A) below 1e-6: type-I singularity.
class SerialSingular : public core::SingularityError {
 public:
  explicit SerialSingular(ChainFailure f);
  ChainFailure failure;
};

// Type-II singularity: the reduced statics matrix (or the DAE's saddle matrix) is singular.
class ParallelSingular : public core::SingularityError {
 public:
  ParallelSingular(const std::string& what, double rcond);
  double rcond;
};

// Tracking mode: the nearest solution has a different code than the previous sample.
class BranchSwitch : public core::ModelError {
 public:
  BranchSwitch(int chain, int oldCode, int newCode);
  int chain, oldCode, newCode;
};

}  // namespace mechsim::rrrur3
