#pragma once
// The Mechanism contract for rrrur3: description, parameter sets (default, thesis), IK with branch
// codes, FK (task angles Z-Y-Z: refused near θ = 0, where only R is defined, rrrur3.md §8.6), the 78×78
// inverse dynamics with all 72 reactions, instantaneous forward dynamics, energy, the GGL DAE and
// sample task points (the thesis path, then unreachable poses that IK must refuse).
//
// Mechanism parameters are the model's names (Parameters::names()) plus the DAE's external load
// "fe.fx" … "fe.mz" (default 0).
#include "mechsim/mechanism.hpp"

namespace mechsim::rrrur3_plugin {

Mechanism* createMechanism() noexcept;

}  // namespace mechsim::rrrur3_plugin
