// mechsim-worker: runs one component for a host in a process of its own (host/README.md,
// "Isolated components"). Started by IsolatedComponent as
//   mechsim-worker FD plugin FILE KIND      a kind of the plugin library FILE
//   mechsim-worker FD fmu FILE INSTANCE     the FMU FILE, instantiated as INSTANCE
// with FD the shared-memory channel it inherited. It is not meant to be run by hand.
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

#include "component_server.hpp"
#include "mechsim/fmi/import/imported_fmu.hpp"
#include "mechsim/host/plugin_loader.hpp"
#include "shared_channel.hpp"

int main(int argc, char** argv) {
  using namespace mechsim;
  if (argc != 5) {
    std::cerr << "mechsim-worker: runs a component for mechsim; it is started by `mechsim run`, not by hand\n";
    return 2;
  }
  host::SharedChannel channel = host::SharedChannel::attach(std::atoi(argv[1]));
  const std::string source = argv[2], file = argv[3], name = argv[4];
  host::worker::CallLog log;
  std::shared_ptr<Component> component;
  std::string failure;
  try {
    if (source == "plugin") {
      component = host::Plugin::load(file)->createComponent(name);
    } else {
      const fmi::FmuLog forward = [&log](const fmi::FmuLogMessage& m) { log.add({m.status, m.category, m.message}); };
      component = fmi::importFmu(file, name, forward).component;
    }
  } catch (const std::exception& e) {
    failure = e.what();
  }
  return host::worker::serveComponent(channel, std::move(component), failure, log);
}
