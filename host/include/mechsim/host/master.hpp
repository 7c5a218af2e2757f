#pragma once
// The master algorithm (ARCHITECTURE §3). At the start time: enterInitialization for every
// component, then the initialization exchange (each component leaves initialization just before its
// outputs are first read) and a recorded row. Then for each communication step t -> t + h:
//   1. every component doStep(t, h), in parallel on the StepPool, inputs held;
//   2. the exchange at t + h in plan order (feedforward chains see no delay);
//   3. a recorded row at t + h (values after the exchange, so feedthrough outputs are current).
// Results do not depend on the number of threads: steps are independent and everything else runs
// on the calling thread in a fixed order.
#include <functional>
#include <string>

#include "mechsim/host/diagram.hpp"
#include "mechsim/host/result_sink.hpp"

namespace mechsim::host {

struct RunOptions {
  unsigned threads = 2;
  // Called with the completed fraction whenever it passes another whole percent.
  std::function<void(double)> progress;
  // Status::warning messages from components (the run goes on).
  std::function<void(const std::string&)> warning;
};

// Throws HostError naming the component, the call and the time of the first failure; every row
// before that time has been passed to `sink`. Components are terminated in every case.
void runDiagram(Diagram& diagram, ResultSink& sink, const RunOptions& options = {});

}  // namespace mechsim::host
