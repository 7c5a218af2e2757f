#pragma once
// Balanced gait: the lateral sway pivot A of the gait (gait.hpp) chosen so that the ZMP (centre of
// pressure of the stance foot) of the full multibody model, from physical-mode inverse dynamics,
// is centred laterally on the stance sole through single support.
#include "mechsim/humanoid/gait.hpp"
#include "mechsim/humanoid/inverse_dynamics.hpp"

namespace mechsim::humanoid {

struct ZmpExcursion {
  double maxLateral = 0.0;       // max |ZMP_y − S_y| over single support [m] (foot frame y)
  double minForward = 0.0, maxForward = 0.0;  // ZMP x − S_x range [m]
  bool insideSole = false;       // every sample inside the sole rectangle with f_z > 0
};

// Physical-mode ZMP of the gait sampled every dt (the model's id.mode is ignored: physical is used).
ZmpExcursion zmpExcursion(const HumanoidModel& model, const GaitParameters& gait, double dt = 0.005);

// Golden-section search of the pivot in [0, 2 · lateralHalfWidth] minimising maxLateral.
double balancedSwayPivot(const HumanoidModel& model, GaitParameters gait, double dt = 0.005);

}  // namespace mechsim::humanoid
