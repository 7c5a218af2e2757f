#pragma once
// Balanced gait: the lateral sway pivot A of the gait (gait.hpp) chosen so that the ZMP (centre of
// pressure of the stance foot) of the full multibody model, from physical-mode inverse dynamics,
// stays inside the stance sole with the largest margin to its nearest edge through single support.
// The sway moves the ZMP laterally and, weakly, forward (about 0.03 m of heel margin per m of A on
// the default model), so maximising the smallest margin to all four edges trades a little lateral
// centring for heel margin where the sagittal gait brings the ZMP close to the heel.
#include "mechsim/humanoid/gait.hpp"
#include "mechsim/humanoid/inverse_dynamics.hpp"

namespace mechsim::humanoid {

struct ZmpExcursion {
  double maxLateral = 0.0;       // max |ZMP_y − S_y| over single support [m] (foot frame y)
  double minForward = 0.0, maxForward = 0.0;  // ZMP x − S_x range [m]
  double minMargin = 0.0;        // smallest distance of the ZMP from the sole edge [m] (< 0 outside, −∞ undefined)
  bool insideSole = false;       // every sample inside the sole rectangle with a normal force
};

// Physical-mode ZMP of the gait sampled every dt (the model's id.mode is ignored: physical is used).
ZmpExcursion zmpExcursion(const HumanoidModel& model, const GaitParameters& gait, double dt = 0.005);

// Golden-section search of the pivot in [0, 2 · lateralHalfWidth] maximising minMargin (concave in
// A: the lateral margin is concave and the heel and toe margins nearly linear), to 10 µm.
double balancedSwayPivot(const HumanoidModel& model, GaitParameters gait, double dt = 0.0025);

}  // namespace mechsim::humanoid
