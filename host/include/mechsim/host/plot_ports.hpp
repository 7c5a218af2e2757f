#pragma once
// The ports of a run's components, for `mechsim plot`: which recorded variable belongs to which port.
#include "mechsim/host/diagram.hpp"
#include "mechsim/host/plot.hpp"

namespace mechsim::host {

// Every element of a port of every instance; a variable in two ports is given its first.
PortOfVariable portsOf(const Diagram& diagram);

}  // namespace mechsim::host
