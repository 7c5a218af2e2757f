#pragma once
// Checks of one component kind against the Component contract (interfaces/mechsim/component.hpp).
// Each takes a factory so it can make as many fresh instances as it needs.
//
// The "standard run" they share: start values for every parameter and input, enterInitialization(
// 1e-8, 0, 10), exitInitialization, then 20 steps of 1 ms with the inputs held.
#include <functional>
#include <memory>

#include "mechsim/component.hpp"
#include "mechsim/conformance/result.hpp"

namespace mechsim::conformance {

using ComponentFactory = std::function<std::shared_ptr<Component>()>;

// component.instantiate: the factory gives an instance whose info().kind is `kind`.
Finding checkInstantiate(const ComponentFactory& make, const std::string& kind);
// component.metadata: unique value references and names; FMI 3.0 causality/variability/initial
// combinations; SI units; finite start values; ports naming existing variables of their causality;
// dependsOn only on outputs and only naming inputs.
Finding checkMetadata(const ComponentFactory& make);
// component.run: the standard run succeeds and every output is finite throughout.
Finding checkStandardRun(const ComponentFactory& make);
// component.lifecycle: every out-of-order call returns an error status with a message, never ok.
Finding checkLifecycle(const ComponentFactory& make);
// component.determinism: two fresh instances give bit-identical outputs; so does stepping again
// after restoreState of a state saved before the step.
Finding checkDeterminism(const ComponentFactory& make);
// component.independence: two instances with different inputs, called alternately, give the outputs
// each gives alone (no hidden shared state).
Finding checkIndependence(const ComponentFactory& make);
// component.threads: two instances stepped at the same time on two threads give the outputs of
// stepping them one after the other.
Finding checkThreads(const ComponentFactory& make);
// component.invalid_values: NaN/±Inf parameters and inputs are refused with an error status; absurd
// parameter values (0, ±1e30) give an error status or finite outputs, never non-finite ones.
Finding checkInvalidValues(const ComponentFactory& make);
// component.feedthrough: setting an input between steps changes no output that does not declare a
// dependency on it (dependsOn), so the host's exchange order and algebraic-loop test can trust it.
Finding checkFeedthrough(const ComponentFactory& make);
// component.step_size: varying communication steps are accepted if canHandleVariableStepSize, and
// otherwise a step size other than the first is refused with an error status.
Finding checkStepSize(const ComponentFactory& make);
// component.step_honoured: from the start (start values, and every input moved), the continuous
// Float64 outputs after one step of 2h agree with those after two steps of h to 1e3 x the tolerance
// (relative to max(1, |y|)) and, if they move over h, do not end bit for bit where one step of h ends.
Finding checkStepHonoured(const ComponentFactory& make);
// component.getters: reading every variable and then the outputs several times between steps, or
// reading nothing, leaves the outputs of the steps bit-identical to reading them once per step.
Finding checkGetters(const ComponentFactory& make);
// component.long_horizon: two fresh instances stay bit-identical over 1 s (1005 steps), and states
// saved at 50 ms, 250 ms, 500 ms and 1 s, restored at the end, repeat the 5 steps that followed.
Finding checkLongHorizon(const ComponentFactory& make);

}  // namespace mechsim::conformance
