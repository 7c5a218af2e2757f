#pragma once
// Closed-form inverse kinematics of the 6-RUS robot (rus6.md §5): for every leg θ5 from the reach
// condition on the chosen branch σ_i, θ7, θ8 from the rod direction, rates and accelerations from
// the leg Jacobian in closed form, and the S-joint angles θ10, θ11, θ12 for reporting.
// Errors name every failing leg and the reason (rus6.md §5.8).
#include <array>
#include <string>
#include <vector>

#include "mechsim/core/error.hpp"
#include "mechsim/rus6/leg_kinematics.hpp"
#include "mechsim/rus6/platform_motion.hpp"

namespace mechsim::rus6 {

// σ_i ∈ {+1, −1} per leg (rus6.md §5.3).
using Branch = std::array<int, kLegs>;
enum class AssemblyMode { A, B };
Branch assemblyBranch(AssemblyMode mode);
// σ = sign(x4 · ((S − A) × (B − A))): the side of the line A→S on which the crank lies.
int branchSign(const LegKinematics& k);

enum class IkLevel { position = 0, velocity = 1, acceleration = 2 };

struct SJointAngles {
  Eigen::Vector3d angles = Eigen::Vector3d::Zero();         // θ10, θ11, θ12 (ZXZ, relative to frame 8)
  Eigen::Vector3d rates = Eigen::Vector3d::Zero();
  Eigen::Vector3d accelerations = Eigen::Vector3d::Zero();
  bool degenerate = false;  // sin θ11 < ε_S: rates and accelerations are NaN
};

struct LegSolution {
  LegKinematics k;
  int sigma = 1;
  bool deadCentre = false;  // |D| < ε_D d6 d9: position valid, rates undefined
  SJointAngles sJoint;
};

struct IkSolution {
  PlatformMotion platform;
  std::array<LegSolution, kLegs> legs;
  IkLevel level = IkLevel::position;
  std::vector<std::string> warnings;  // dead-centre legs, degenerate S-joint conventions
};

// The legs that failed, for callers that want more than the message.
class LegFailures {
 public:
  const std::vector<int>& legs() const noexcept { return legs_; }  // 1-based, as in the thesis
 protected:
  explicit LegFailures(std::vector<int> legs) : legs_(std::move(legs)) {}
 private:
  std::vector<int> legs_;
};
class UnreachableLegsError : public core::UnreachableError, public LegFailures {
 public:
  UnreachableLegsError(const std::string& message, std::vector<int> legs)
      : core::UnreachableError(message), LegFailures(std::move(legs)) {}
};
class SingularLegsError : public core::SingularityError, public LegFailures {
 public:
  SingularLegsError(const std::string& message, std::vector<int> legs)
      : core::SingularityError(message), LegFailures(std::move(legs)) {}
};

// Leg level (i 0-based), from the S centre in world components. Position throws
// UnreachableLegsError (out of reach) or SingularLegsError (U-joint gimbal); velocity and
// acceleration throw SingularLegsError at the crank dead-centre.
void solveLegPosition(const Model& model, int i, const Eigen::Vector3d& S, int sigma, LegSolution& leg);
void solveLegVelocity(const Model& model, int i, const Eigen::Vector3d& Sdot, LegSolution& leg);
void solveLegAcceleration(const Model& model, int i, const Eigen::Vector3d& Sddot, LegSolution& leg);
// S-joint angles (and rates, accelerations up to `level`) from the rod and platform frames (rus6.md §5.6).
void solveSJoint(const Model& model, int i, const PlatformMotion& platform, IkLevel level, LegSolution& leg);

// Whole robot up to `level`. Throws UnreachableLegsError if any leg is out of reach, else
// SingularLegsError if any is singular, listing every failing leg; InvalidInputError for NaN input.
void inverseKinematics(const Model& model, const PlatformMotion& platform, const Branch& branch, IkLevel level,
                       IkSolution& solution);

}  // namespace mechsim::rus6
