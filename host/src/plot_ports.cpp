#include "mechsim/host/plot_ports.hpp"

#include "mechsim/host/variable_lookup.hpp"

namespace mechsim::host {

PortOfVariable portsOf(const Diagram& diagram) {
  PortOfVariable ports;
  for (const Instance& instance : diagram.instances()) {
    const ComponentInfo info = instance.component->info();
    for (const Port& port : info.ports)
      for (ValueRef ref : port.elements)
        if (const VariableInfo* v = findVariable(info, ref))
          ports.emplace(instance.name + "." + v->name, instance.name + "." + port.name);
  }
  return ports;
}

}  // namespace mechsim::host
