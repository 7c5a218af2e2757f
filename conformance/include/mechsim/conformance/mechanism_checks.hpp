#pragma once
// Checks of a plugin's Mechanism (interfaces/mechsim/mechanism.hpp) on the sample task points it
// provides (samples(); the last rejectedSamples() of them must be refused by IK).
//
// Conventions the checks rely on (stated in the contract headers or here):
// - efforts[k] acts on the k-th actuated velocity coordinate;
// - the DAE input vector u is (efforts, external loads) when dae()->inputSize() is their total, or
//   the efforts alone when it equals their number.
#include <functional>
#include <memory>

#include "mechsim/conformance/result.hpp"
#include "mechsim/mechanism.hpp"

namespace mechsim::conformance {

using MechanismFactory = std::function<std::shared_ptr<Mechanism>()>;

// mechanism.description: unique non-empty names, SI units, one effort per actuated velocity
// coordinate, samples of task size with at least one accepted and one rejected, every named
// parameter set selectable, unknown sets and parameters refused, a DAE of consistent size.
Finding checkDescription(const MechanismFactory& make);
// ik.closure: FK(IK(x)) = x and the IK positions satisfy the DAE's position constraints.
Finding checkIkClosure(const MechanismFactory& make);
// ik.velocity: IK velocities equal finite differences of IK positions along x(t) = x + t ẋ + ½ t² ẍ.
Finding checkIkVelocity(const MechanismFactory& make);
// ik.acceleration: IK accelerations equal second differences of IK positions along the same path.
Finding checkIkAcceleration(const MechanismFactory& make);
// ik.unreachable: every rejected sample is refused with an error status and a message.
Finding checkIkUnreachable(const MechanismFactory& make);
// dynamics.inverse_forward: forwardDynamics under inverseDynamics efforts gives back the commanded
// accelerations, and inverseDynamics of those gives back the efforts.
Finding checkInverseForward(const MechanismFactory& make);
// dynamics.virtual_power: efforts · actuated rates = dE/dt along the DAE motion (zero external loads).
Finding checkVirtualPower(const MechanismFactory& make);
// dynamics.constraint_drift: a 0.1 s forward run of dae() with DaeIntegrator keeps the constraints.
Finding checkConstraintDrift(const MechanismFactory& make);

}  // namespace mechsim::conformance
