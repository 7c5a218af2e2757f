#include "mechsim/host/master.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <memory>
#include <sstream>
#include <utility>

#include "mechsim/host/error.hpp"
#include "mechsim/host/island_partition.hpp"
#include "mechsim/host/step_pool.hpp"
#include "mechsim/host/thread_choice.hpp"
#include "mechsim/host/variable_lookup.hpp"
#include "typed_numbers.hpp"

namespace mechsim::host {

namespace {

using Clock = std::chrono::steady_clock;

// The Component call that reads or writes a batch of `type`, for messages.
const char* getCall(VariableType type) {
  return type == VariableType::float64 ? "getReal" : type == VariableType::boolean ? "getBoolean" : "getInt64";
}
const char* setCall(VariableType type) {
  return type == VariableType::float64 ? "setReal" : type == VariableType::boolean ? "setBoolean" : "setInt64";
}

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Exponential moving average over about eight steps: follows a plant whose cost drifts, ignores one
// preempted step.
void average(double& mean, double sample) { mean = mean == 0.0 ? sample : mean + 0.125 * (sample - mean); }

struct RecordBatch {
  std::size_t instance;
  VariableType type;
  std::vector<ValueRef> refs;
  std::vector<std::size_t> columns;
  std::vector<double> values;
};

// What one island's step writes. Only the thread stepping the island touches it (the master's
// thread reads it after the step), and it starts on its own cache line, so two threads stepping
// two islands never write to the same line. `claimed`, which every thread may try, has a line of
// its own: a thread that finds it taken does not pull the stepping thread's data away.
struct alignas(64) IslandRun {
  const Island* island = nullptr;
  std::vector<RecordBatch> records;
  std::vector<double> slots, values;
  TypedScratch scratch;
  std::vector<double> componentSeconds;  // per island instance, with RunOptions::timeComponents
  std::vector<RunWarning> warnings;
  std::exception_ptr failure;
  double seconds = 0.0;  // time per step, averaged
  alignas(64) std::atomic<bool> claimed{false};
};

// The run's scratch data: slot values, the row, and the islands' working data.
class Run {
 public:
  Run(Diagram& d, ResultSink& sink, const RunOptions& options)
      : d_(d), sink_(sink), options_(options), slots_(d.plan().slotCount), row_(d.recorded().size()),
        local_(d.instances().size()), islands_(d.islands().size()) {
    std::vector<std::size_t> islandOf(d.instances().size());
    for (std::size_t n = 0; n < islands_.size(); ++n) {
      IslandRun& r = islands_[n];
      r.island = &d.islands()[n];
      r.slots.resize(r.island->slotCount);
      r.componentSeconds.resize(r.island->instances.size());
      for (std::size_t k = 0; k < r.island->instances.size(); ++k) {
        islandOf[r.island->instances[k]] = n;
        local_[r.island->instances[k]] = k;
      }
    }
    for (std::size_t k = 0; k < d.recorded().size(); ++k) {
      const RecordedVariable& v = d.recorded()[k];
      auto& records = islands_[islandOf[v.instance]].records;
      const VariableType type = findVariable(component(v.instance).info(), v.ref)->type;
      auto b = std::find_if(records.begin(), records.end(),
                            [&](const RecordBatch& r) { return r.instance == v.instance && r.type == type; });
      if (b == records.end()) b = records.insert(records.end(), {v.instance, type, {}, {}, {}});
      b->refs.push_back(v.ref);
      b->columns.push_back(k);
      b->values.resize(b->refs.size());
    }
  }

  RunStatistics execute() {
    const Experiment& e = d_.experiment();
    const auto steps = static_cast<long long>(std::llround((e.stop - e.start) / e.step));
    std::vector<std::string> labels;
    std::vector<const VariableInfo*> variables;
    for (const auto& r : d_.recorded()) {
      labels.push_back(r.label);
      variables.push_back(r.variable);
    }
    sink_.columns(variables);
    sink_.begin(labels);

    std::vector<RunWarning> warnings;
    for (std::size_t i = 0; i < d_.instances().size(); ++i)
      check(i, component(i).enterInitialization(e.tolerance, e.start, e.stop), "enterInitialization", e.start, warnings);
    exchange(d_.plan().initialization, e.start, slots_, values_, scratch_, warnings, nullptr);
    report(warnings);
    for (auto& r : islands_)
      for (auto& b : r.records) read(b, e.start, r);
    collect();
    sink_.row(e.start, row_);

    RunStatistics statistics;
    statistics.steps = static_cast<std::size_t>(steps);
    const std::function<void(unsigned)> task = [this](unsigned thread) { stepShare(thread); };
    ThreadChoice choice;
    const auto began = Clock::now();  // the choice's clock
    bool wasParallel = false;
    const bool several = options_.threads > 1 && islands_.size() > 1;
    int percent = 0;
    for (long long k = 0; k < steps; ++k) {
      t_ = e.start + static_cast<double>(k) * e.step;  // no accumulated round-off
      next_ = k + 1 == steps ? e.stop : e.start + static_cast<double>(k + 1) * e.step;
      const bool parallel = several && (!options_.adaptive || choice.parallel());
      // Island costs decide the partition. A clock read costs 40-70 ns on this VM (kvm-clock), as
      // much as a step of small components and a tenth of a microsecond per island and row, so
      // they are measured only in the kSampledSteps of a run of parallel steps before each new
      // partition; the first partition of a run uses the costs measured last (none at first: the
      // threads then share the islands by claiming them).
      timeIslands_ = parallel && wasParallel && stepsSincePartition_ >= kRepartitionSteps - kSampledSteps &&
                     stepsSincePartition_ < kRepartitionSteps;
      if (parallel) {
        stepInParallel(task, !wasParallel);
        ++statistics.parallelSteps;
      } else {
        if (wasParallel) pool_->rest();
        for (auto& r : islands_) stepIsland(r);
      }
      wasParallel = parallel;
      collect();
      const auto written = timeIslands_ ? Clock::now() : Clock::time_point{};
      sink_.row(next_, row_);
      if (options_.progress && static_cast<int>(100 * (k + 1) / steps) != percent) {
        percent = static_cast<int>(100 * (k + 1) / steps);
        options_.progress(static_cast<double>(k + 1) / static_cast<double>(steps));
      }
      if (timeIslands_) average(rowSeconds_, since(written));
      if (several) choice.took(choice.timing() ? since(began) : 0.0);
    }
    for (std::size_t i = 0; i < d_.instances().size(); ++i)
      check(i, component(i).terminate(), "terminate", e.stop, warnings);
    report(warnings);
    if (options_.timeComponents) {
      statistics.componentSeconds.resize(d_.instances().size());
      for (const auto& r : islands_)
        for (std::size_t k = 0; k < r.island->instances.size(); ++k)
          statistics.componentSeconds[r.island->instances[k]] = r.componentSeconds[k];
    }
    return statistics;
  }

  // After a failure: leave every component in its final state; their errors no longer matter.
  void terminateAll() noexcept {
    for (std::size_t i = 0; i < d_.instances().size(); ++i) component(i).terminate();
  }

 private:
  // Islands are handed to threads afresh this often (their costs drift with the plants' work).
  static constexpr int kRepartitionSteps = 64;
  static constexpr int kSampledSteps = 8;
  static constexpr double kMoveMargin = 0.05;

  Component& component(std::size_t i) const { return *d_.instances()[i].component; }

  // Adds warnings to `warnings` and throws on errors. `refs` names the variables of a
  // getReal/setReal; `purpose` says why they were read.
  void check(std::size_t i, Status s, const char* call, double t, std::vector<RunWarning>& warnings,
             const std::vector<ValueRef>* refs = nullptr, const char* purpose = "") const {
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
      warnings.push_back({in.name, call, t, component(i).lastMessage(), os.str()});
      return;
    }
    if (s == Status::discard) os << " (the master does not retry discarded steps)";
    throw HostError(os.str());
  }

  void report(std::vector<RunWarning>& warnings) const {
    if (options_.warning)
      for (const auto& w : warnings) options_.warning(w);
    warnings.clear();
  }

  std::string names(std::size_t i, const std::vector<ValueRef>& refs) const {
    std::string list;
    for (ValueRef r : refs) list += (list.empty() ? "" : ", ") + findVariable(component(i).info(), r)->name;
    return list;
  }

  // Adds each call's time to its component when `timed` is given.
  void exchange(const std::vector<ExchangeAction>& actions, double t, std::vector<double>& slots,
                std::vector<double>& values, TypedScratch& scratch, std::vector<RunWarning>& warnings,
                IslandRun* timed) const {
    for (const auto& a : actions) {
      Component& c = component(a.instance);
      const auto start = timed ? Clock::now() : Clock::time_point{};
      switch (a.type) {
        case ExchangeAction::Type::exitInitialization:
          check(a.instance, c.exitInitialization(), "exitInitialization", t, warnings);
          break;
        case ExchangeAction::Type::getOutputs:
          values.resize(a.refs.size());
          check(a.instance, readNumbers(c, a.valueType, a.refs, values.data(), scratch), getCall(a.valueType), t,
                warnings, &a.refs);
          for (std::size_t k = 0; k < a.slots.size(); ++k) slots[a.slots[k]] = values[k];
          break;
        case ExchangeAction::Type::setInputs:
          values.resize(a.refs.size());
          for (std::size_t k = 0; k < a.slots.size(); ++k) values[k] = slots[a.slots[k]];
          check(a.instance, writeNumbers(c, a.valueType, a.refs, values.data(), scratch), setCall(a.valueType), t,
                warnings, &a.refs);
          break;
      }
      if (timed) timed->componentSeconds[local_[a.instance]] += since(start);
    }
  }

  void read(RecordBatch& b, double t, IslandRun& r) const {
    const auto start = options_.timeComponents ? Clock::now() : Clock::time_point{};
    check(b.instance, readNumbers(component(b.instance), b.type, b.refs, b.values.data(), r.scratch), getCall(b.type),
          t, r.warnings, &b.refs, " for recording");
    if (options_.timeComponents) r.componentSeconds[local_[b.instance]] += since(start);
  }

  // One island's step, exchange and recorded values, on whichever thread claimed it.
  void stepIsland(IslandRun& r) const {
    const auto start = timeIslands_ ? Clock::now() : Clock::time_point{};
    const bool timed = options_.timeComponents;
    try {
      for (std::size_t i : r.island->instances) {
        const auto called = timed ? Clock::now() : Clock::time_point{};
        const Status s = component(i).doStep(t_, d_.experiment().step);
        if (timed) r.componentSeconds[local_[i]] += since(called);
        check(i, s, "doStep", t_, r.warnings);
      }
      exchange(r.island->step, next_, r.slots, r.values, r.scratch, r.warnings, timed ? &r : nullptr);
      for (auto& b : r.records) read(b, next_, r);
    } catch (...) {
      r.failure = std::current_exception();
    }
    if (timeIslands_) average(r.seconds, since(start));
  }

  void claim(IslandRun& r) const {
    if (!r.claimed.load(std::memory_order_relaxed) && !r.claimed.exchange(true, std::memory_order_acq_rel))
      stepIsland(r);
  }

  // Thread `thread`'s islands, then, from the back, those other threads have not begun.
  void stepShare(unsigned thread) {
    for (std::size_t n : partition_[thread]) claim(islands_[n]);
    for (std::size_t other = 1; other < partition_.size(); ++other) {
      const auto& list = partition_[(thread + other) % partition_.size()];
      for (auto n = list.rbegin(); n != list.rend(); ++n) claim(islands_[*n]);
    }
  }

  // `first`: the first of a run of parallel steps, partitioned from the costs measured on one thread.
  void stepInParallel(const std::function<void(unsigned)>& task, bool first) {
    if (!pool_)  // created when first used: a run that never uses it does not start a thread
      pool_ = std::make_unique<StepPool>(
          static_cast<unsigned>(std::min<std::size_t>(options_.threads, islands_.size())));
    if (first || stepsSincePartition_ == kRepartitionSteps) {
      std::vector<double> cost;
      for (const auto& r : islands_) cost.push_back(r.seconds);
      auto better = partitionIslands(cost, pool_->threads(), rowSeconds_);
      // An island moved to another thread finds none of its data in that core's cache (and frees
      // memory another thread allocated). Two equal rus6 loops, whose measured costs cross and
      // would swap threads every 64 steps, ran at 1.75x against 1.91x without repartitioning in a
      // pair of runs on the idle VM. Move only for a clear gain.
      if (partition_.empty() || makespan(better, cost, rowSeconds_) <
                                    (1.0 - kMoveMargin) * makespan(partition_, cost, rowSeconds_))
        partition_ = std::move(better);
      stepsSincePartition_ = 0;
    }
    ++stepsSincePartition_;
    for (auto& r : islands_) r.claimed.store(false, std::memory_order_relaxed);  // published by start()
    pool_->run(task);
  }

  // Reports warnings and the first failure in island order, then fills the row.
  void collect() {
    for (auto& r : islands_) {
      report(r.warnings);
      if (r.failure) std::rethrow_exception(std::exchange(r.failure, nullptr));
    }
    for (const auto& r : islands_)
      for (const auto& b : r.records)
        for (std::size_t k = 0; k < b.refs.size(); ++k) row_[b.columns[k]] = b.values[k];
  }

  Diagram& d_;
  ResultSink& sink_;
  const RunOptions& options_;
  std::vector<double> slots_, row_, values_;  // initialization exchange and the row
  TypedScratch scratch_;                      // of the initialization exchange
  std::vector<std::size_t> local_;            // instance -> its index in its island
  std::vector<IslandRun> islands_;
  std::unique_ptr<StepPool> pool_;
  std::vector<std::vector<std::size_t>> partition_;
  int stepsSincePartition_ = 0;
  double rowSeconds_ = 0.0;  // time per row on the master's thread, averaged
  double t_ = 0.0, next_ = 0.0;
  bool timeIslands_ = false;  // this step measures its islands' costs
};

}  // namespace

RunStatistics runDiagram(Diagram& diagram, ResultSink& sink, const RunOptions& options) {
  if (options.threads < 1) throw HostError("the number of threads must be at least 1");
  Run run(diagram, sink, options);
  try {
    return run.execute();
  } catch (...) {
    run.terminateAll();
    throw;
  }
}

}  // namespace mechsim::host
