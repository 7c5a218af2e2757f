#pragma once
// The master algorithm (ARCHITECTURE.md §3). At the start time: enterInitialization for every
// component, then the initialization exchange (each component leaves initialization just before its
// outputs are first read) and a recorded row. Then for each communication step t -> t + h, island by
// island (islands.hpp: the parts no connection joins):
//   1. every component of the island doStep(t, h), inputs held;
//   2. the island's part of the exchange at t + h in plan order (feedforward chains see no delay);
//   3. its recorded values at t + h (after the exchange, so feedthrough outputs are current);
// then the row at t + h. Islands share nothing, so an island may run ahead of the others: the master
// hands each thread of its StepPool whole islands for a batch of steps (a few milliseconds of work),
// keeps their recorded values, and then writes the batch's rows, reporting at each communication
// point every island's warnings and then its failure in island order. ThreadChoice decides per batch
// from measured times whether more than one thread pays. Results do not depend on the number of
// threads or on that choice: each island runs in a fixed order on one thread at a time, and what
// is reported does not depend on how far the other islands got.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "mechsim/host/diagram.hpp"
#include "mechsim/host/result_sink.hpp"

namespace mechsim::host {

// A Status::warning of a component call; the run goes on.
struct RunWarning {
  std::string component;  // instance name
  std::string call;       // "doStep", "getReal", ...
  double time = 0.0;      // the communication point of the call
  std::string message;    // the component's own message
  std::string text;       // all of it in one line: component, kind, call, variables, time, message
};

struct RunOptions {
  unsigned threads = 2;
  // Called with the completed fraction whenever it passes another whole percent.
  std::function<void(double)> progress;
  // Every Status::warning of a component, in island order at each communication point.
  std::function<void(const RunWarning&)> warning;
  // false: every step on min(threads, islands) threads, whether that pays or not (tests, benchmarks).
  bool adaptive = true;
  // Measure each component's time (its doStep, getReal and setReal calls) into RunStatistics.
  bool timeComponents = false;
};

struct RunStatistics {
  std::size_t steps = 0;
  std::size_t parallelSteps = 0;  // steps run on more than one thread
  // Per instance, seconds spent in its calls during the steps (empty unless timeComponents).
  std::vector<double> componentSeconds;
};

// Throws HostError naming the component, the call and the time of the first failure; every row
// before that time has been passed to `sink`. Components are terminated in every case.
RunStatistics runDiagram(Diagram& diagram, ResultSink& sink, const RunOptions& options = {});

}  // namespace mechsim::host
