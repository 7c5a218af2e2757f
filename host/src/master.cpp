#include "mechsim/host/master.hpp"

#include <cmath>
#include <functional>
#include <sstream>

#include "mechsim/host/error.hpp"
#include "mechsim/host/step_pool.hpp"
#include "mechsim/host/variable_lookup.hpp"

namespace mechsim::host {

namespace {

// The run's scratch data: slot values, the row, per-component step status and record batches.
class Run {
 public:
  Run(Diagram& d, ResultSink& sink, const RunOptions& options)
      : d_(d), sink_(sink), options_(options), slots_(d.plan().slotCount), row_(d.recorded().size()),
        status_(d.instances().size(), Status::ok), batches_(d.instances().size()) {
    for (std::size_t k = 0; k < d.recorded().size(); ++k) {
      const RecordedVariable& r = d.recorded()[k];
      batches_[r.instance].refs.push_back(r.ref);
      batches_[r.instance].columns.push_back(k);
    }
  }

  void execute() {
    const Experiment& e = d_.experiment();
    const auto steps = static_cast<long long>(std::llround((e.stop - e.start) / e.step));
    std::vector<std::string> labels;
    for (const auto& r : d_.recorded()) labels.push_back(r.label);
    sink_.begin(labels);

    for (std::size_t i = 0; i < d_.instances().size(); ++i)
      check(i, component(i).enterInitialization(e.tolerance, e.start, e.stop), "enterInitialization", e.start);
    exchange(d_.plan().initialization, e.start);
    record(e.start);

    StepPool pool(options_.threads);
    const std::function<void(std::size_t)> step = [this](std::size_t i) { status_[i] = component(i).doStep(t_, d_.experiment().step); };
    int percent = 0;
    for (long long k = 0; k < steps; ++k) {
      t_ = e.start + static_cast<double>(k) * e.step;  // no accumulated round-off
      pool.run(d_.instances().size(), step);
      for (std::size_t i = 0; i < status_.size(); ++i) check(i, status_[i], "doStep", t_);
      const double next = k + 1 == steps ? e.stop : e.start + static_cast<double>(k + 1) * e.step;
      exchange(d_.plan().step, next);
      record(next);
      if (options_.progress && static_cast<int>(100 * (k + 1) / steps) != percent) {
        percent = static_cast<int>(100 * (k + 1) / steps);
        options_.progress(static_cast<double>(k + 1) / static_cast<double>(steps));
      }
    }
    for (std::size_t i = 0; i < d_.instances().size(); ++i) check(i, component(i).terminate(), "terminate", e.stop);
  }

  // After a failure: leave every component in its final state; their errors no longer matter.
  void terminateAll() noexcept {
    for (std::size_t i = 0; i < d_.instances().size(); ++i) component(i).terminate();
  }

 private:
  struct RecordBatch {
    std::vector<ValueRef> refs;
    std::vector<std::size_t> columns;
    std::vector<double> values;
  };

  Component& component(std::size_t i) const { return *d_.instances()[i].component; }

  // `refs` names the variables of a getReal/setReal; `purpose` says why they were read.
  void check(std::size_t i, Status s, const char* call, double t, const std::vector<ValueRef>* refs = nullptr,
             const char* purpose = "") {
    if (s == Status::ok) return;
    const Instance& in = d_.instances()[i];
    std::ostringstream os;
    os.precision(10);
    os << "component '" << in.name << "' (kind " << in.kind << "): " << call;
    if (refs != nullptr) os << "(" << names(i, *refs) << ")" << purpose;
    os << " at t = " << t << " s";
    if (std::string(call) == "doStep") os << " (h = " << d_.experiment().step << " s)";
    os << " returned " << toString(s) << ": " << component(i).lastMessage();
    if (s == Status::warning) {
      if (options_.warning) options_.warning(os.str());
      return;
    }
    if (s == Status::discard) os << " (the master does not retry discarded steps)";
    throw HostError(os.str());
  }

  std::string names(std::size_t i, const std::vector<ValueRef>& refs) const {
    std::string list;
    for (ValueRef r : refs) list += (list.empty() ? "" : ", ") + findVariable(component(i).info(), r)->name;
    return list;
  }

  void exchange(const std::vector<ExchangeAction>& actions, double t) {
    for (const auto& a : actions) {
      Component& c = component(a.instance);
      switch (a.type) {
        case ExchangeAction::Type::exitInitialization:
          check(a.instance, c.exitInitialization(), "exitInitialization", t);
          break;
        case ExchangeAction::Type::getOutputs:
          values_.resize(a.refs.size());
          check(a.instance, c.getReal(a.refs.data(), a.refs.size(), values_.data()), "getReal", t, &a.refs);
          for (std::size_t k = 0; k < a.slots.size(); ++k) slots_[a.slots[k]] = values_[k];
          break;
        case ExchangeAction::Type::setInputs:
          values_.resize(a.refs.size());
          for (std::size_t k = 0; k < a.slots.size(); ++k) values_[k] = slots_[a.slots[k]];
          check(a.instance, c.setReal(a.refs.data(), a.refs.size(), values_.data()), "setReal", t, &a.refs);
          break;
      }
    }
  }

  void record(double t) {
    for (std::size_t i = 0; i < batches_.size(); ++i) {
      RecordBatch& b = batches_[i];
      if (b.refs.empty()) continue;
      b.values.resize(b.refs.size());
      check(i, component(i).getReal(b.refs.data(), b.refs.size(), b.values.data()), "getReal", t, &b.refs,
            " for recording");
      for (std::size_t k = 0; k < b.refs.size(); ++k) row_[b.columns[k]] = b.values[k];
    }
    sink_.row(t, row_);
  }

  Diagram& d_;
  ResultSink& sink_;
  const RunOptions& options_;
  std::vector<double> slots_, row_, values_;
  std::vector<Status> status_;
  std::vector<RecordBatch> batches_;
  double t_ = 0.0;
};

}  // namespace

void runDiagram(Diagram& diagram, ResultSink& sink, const RunOptions& options) {
  if (options.threads < 1) throw HostError("the number of threads must be at least 1");
  Run run(diagram, sink, options);
  try {
    run.execute();
  } catch (...) {
    run.terminateAll();
    throw;
  }
}

}  // namespace mechsim::host
