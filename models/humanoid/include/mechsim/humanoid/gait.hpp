#pragma once
// Walking-trajectory generator (humanoid.md §9): inverted-pendulum pelvis and cosine ankle trajectories
// with analytic first and second derivatives.
//   R0: the thesis formulas literally, T = 0.25 s, defined on [0, T] only.
//   R1 (default): steps of T_s = 2T, alternating stance (right leg swings first), footholds l_s
//      apart, IPM per step with the printed (self-consistent) signs.
// Datum A1: pelvis z_h above the stance-ankle centre; A2: z_h above the ground.
// Optional lateral sway: the lateral IPM (3.3.16 with "−", periodic), pivot `swayPivot` lateral of
// the pelvis line: y_c = s_st A (1 − cosh(w(τ − T_s/2)) / cosh(wT_s/2)); A = 0 is the planar gait.
#include "mechsim/humanoid/leg_ik.hpp"

namespace mechsim::humanoid {

enum class GaitMode { R0, R1 };
enum class GaitDatum { A1, A2 };
enum class SwingReference { world, pelvis };

struct GaitParameters {
  GaitMode mode = GaitMode::R1;
  double T = 0.25, stepTime = 0.5;
  int nSteps = 2;
  double xh0 = -0.15, zh = 0.74, ls = 0.3, hf = 0.1;
  GaitDatum datum = GaitDatum::A1;
  SwingReference swingReference = SwingReference::world;
  Side firstSwing = Side::right;
  double lateralHalfWidth = 0.2107;  // y_21 + y_43
  double ankleHeight = 0.085;        // z_1110 + z_1312: ankle centre above the sole plane
  double gravity = 9.81;
  double swayPivot = 0.0;            // A [m]; 0: planar thesis gait
};

struct GaitSample {
  FrameMotion pelvis;   // point c
  FrameMotion ankle[2]; // ankle centres A, foot orientation flat
  bool stance[2] = {false, false};
  int step = 0;

  // The leg-IK target of this sample: pelvis c and the ankle centres A as foot points (the default
  // ik.foot_point), arms and trunk at zero.
  IkTarget ikTarget() const;
};

class Gait {
 public:
  explicit Gait(GaitParameters p);
  const GaitParameters& parameters() const noexcept { return p_; }
  double omega() const noexcept { return w_; }
  double endTime() const noexcept;
  // Throws InvalidInputError outside the defined span (R0: "R0 is defined on [0, 0.25] s"). R1 at
  // its end point n·T_s returns the first instant of step n (the new stance, as at every k·T_s).
  GaitSample sample(double t) const;

 private:
  GaitParameters p_;
  double w_;
};

}  // namespace mechsim::humanoid
