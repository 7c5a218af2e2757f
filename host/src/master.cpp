#include "mechsim/host/master.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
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
  switch (type) {
    case VariableType::float64: return "getReal";
    case VariableType::boolean: return "getBoolean";
    case VariableType::string: return "getString";
    default: return "getInt64";
  }
}
const char* setCall(VariableType type) {
  switch (type) {
    case VariableType::float64: return "setReal";
    case VariableType::boolean: return "setBoolean";
    case VariableType::string: return "setString";
    default: return "setInt64";
  }
}

// The exchange's String values: a slot of a String output holds its text here (and nothing in the
// slots of numbers), with the pointers getString and setString take.
struct TextSlots {
  std::vector<std::string> texts;
  std::vector<const char*> pointers;
};

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Exponential moving average over about eight steps, `sample` being the mean of `steps` of them:
// follows a plant whose cost drifts (an IDA run costs several times more per step in its first
// steps than later), ignores one preempted step.
void average(double& mean, double sample, std::size_t steps) {
  mean = mean == 0.0 ? sample : mean + (1.0 - std::pow(0.875, static_cast<double>(steps))) * (sample - mean);
}

// The recorded variables of one instance and type, read with one call; `offset` is where their
// values start in a recorded step of the island's history (of texts for a String batch).
struct RecordBatch {
  std::size_t instance;
  VariableType type;
  std::vector<ValueRef> refs;
  std::vector<std::size_t> columns;
  std::size_t offset = 0;
};

// What one island's batch of steps writes. Only the thread stepping the island touches it (the
// master's thread reads it after the batch), and it starts on its own cache line, so two threads
// stepping two islands never write to the same line. `claimed`, which every thread may try, has a
// line of its own: a thread that finds it taken does not pull the stepping thread's data away.
struct alignas(64) IslandRun {
  const Island* island = nullptr;
  std::vector<RecordBatch> records;
  std::size_t recordedValues = 0;  // per step, over all of `records` but the String ones
  std::size_t recordedTexts = 0;   // per step, of the String records
  std::vector<double> history;     // recorded values, step after step of the batch
  std::vector<std::string> texts;  // recorded String values, step after step of the batch
  std::vector<const char*> pointers;  // getString's answer
  std::vector<double> slots, values;
  TextSlots textSlots;
  TypedScratch scratch;
  std::vector<double> componentSeconds;  // per island instance, with RunOptions::timeComponents
  std::vector<RunWarning> warnings;
  std::vector<std::size_t> warningsAfter;  // warnings.size() after each step of the batch
  std::exception_ptr failure;
  std::size_t done = 0;  // steps of the batch completed; a failure happened in the next one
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
      r.textSlots.texts.resize(r.island->slotCount);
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
      if (b == records.end()) b = records.insert(records.end(), {v.instance, type, {}, {}, 0});
      b->refs.push_back(v.ref);
      b->columns.push_back(k);
    }
    for (auto& r : islands_) {
      for (auto& b : r.records) {
        std::size_t& count = b.type == VariableType::string ? r.recordedTexts : r.recordedValues;
        b.offset = count;
        count += b.refs.size();
      }
      // A batch's history stays within about 8 MiB of recorded values whatever the row's width.
      const std::size_t width = std::max<std::size_t>(1, r.recordedValues + 4 * r.recordedTexts);
      longestBatch_ = std::min(longestBatch_, std::max<std::size_t>(1, (std::size_t{1} << 20) / width));
      if (r.recordedTexts > 0) texts_.resize(d.recorded().size());
    }
  }

  RunStatistics execute() {
    const Experiment& e = d_.experiment();
    steps_ = static_cast<long long>(std::llround((e.stop - e.start) / e.step));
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
    textSlots_.texts.resize(slots_.size());
    exchange(d_.plan().initialization, e.start, slots_, textSlots_, values_, scratch_, warnings, nullptr);
    report(warnings);
    for (auto& r : islands_) {
      r.history.resize(r.recordedValues);
      r.texts.resize(r.recordedTexts);
      try {
        record(r, 0, e.start);
      } catch (...) {
        r.failure = std::current_exception();
      }
      r.warningsAfter.assign(1, r.warnings.size());
    }
    emit(0, 1);

    RunStatistics statistics;
    statistics.steps = static_cast<std::size_t>(steps_);
    const std::function<void(unsigned)> task = [this](unsigned thread) { stepShare(thread); };
    ThreadChoice choice;
    const auto began = Clock::now();  // the choice's clock
    bool wasParallel = false;
    const bool several = options_.threads > 1 && islands_.size() > 1;
    for (long long k = 0; k < steps_;) {
      first_ = k;
      const bool choosing = several && options_.adaptive && k >= kWarmUpSteps;
      const bool parallel = several && (options_.adaptive ? choosing && choice.parallel() : true);
      batch_ = static_cast<std::size_t>(
          std::min<long long>(batchLength(parallel ? kBatchSeconds : kSerialBatchSeconds), steps_ - k));
      for (auto& r : islands_) {
        r.history.resize(batch_ * r.recordedValues);
        r.texts.resize(batch_ * r.recordedTexts);
      }
      if (parallel) {
        stepInParallel(task, !wasParallel);
        statistics.parallelSteps += batch_;
      } else {
        if (wasParallel) pool_->rest();
        for (auto& r : islands_) stepIsland(r);
      }
      wasParallel = parallel;
      const auto written = Clock::now();
      emit(k + 1, batch_);
      average(rowSeconds_, since(written) / static_cast<double>(batch_), batch_);
      k += static_cast<long long>(batch_);
      if (choosing) choice.took(since(began), static_cast<long long>(batch_));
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
  // A parallel batch is about this much work of all islands together: enough that handing it to
  // another thread (about 1 us between spinning threads on this VM, tens of microseconds to wake
  // one) and the variation of an island's cost over the steps of a batch (an IDA error-test failure,
  // a Jacobian, a phase of the motion where one plant works harder) are small against it: the
  // threads wait for each other once per batch. scenario_threads_bench, quiet 2-core VM: two unequal
  // plant loops (two_mechanisms.yaml) at 4 / 16 / 64 ms reached 0.88 / 0.89 / 0.90-0.92 of their
  // load-balance bound, two equal ones 0.85 / 0.95 / 0.93-0.94. On one thread a batch hands
  // nothing over; it is short so that the master's trials of one thread are short.
  static constexpr double kBatchSeconds = 64e-3;
  static constexpr double kSerialBatchSeconds = 0.5e-3;
  static constexpr double kMoveMargin = 0.05;
  // The choice of threads begins after this many steps on one thread: an integrator's first steps
  // cost several times its later ones, and differently on each island (two_mechanisms.yaml: 190 us
  // per step in the first 6, 50 us after 60), so a trial among them compares unlike steps; it lost
  // and kept 1 run in 10 on one thread.
  static constexpr long long kWarmUpSteps = 64;

  Component& component(std::size_t i) const { return *d_.instances()[i].component; }

  // t_k = start + k h without accumulated round-off; the last point is the stop time itself.
  double timeAt(long long k) const {
    const Experiment& e = d_.experiment();
    return k == steps_ && k > 0 ? e.stop : e.start + static_cast<double>(k) * e.step;
  }

  // Steps in the next batch: one at first (it measures the islands), then about `seconds` of work.
  std::size_t batchLength(double seconds) const {
    double perStep = 0.0;
    for (const auto& r : islands_) perStep += r.seconds;
    if (perStep <= 0.0) return 1;
    return static_cast<std::size_t>(std::clamp(std::ceil(seconds / perStep), 1.0,
                                               static_cast<double>(longestBatch_)));
  }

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
  void exchange(const std::vector<ExchangeAction>& actions, double t, std::vector<double>& slots, TextSlots& text,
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
          if (a.valueType == VariableType::string) {
            text.pointers.assign(a.refs.size(), nullptr);
            check(a.instance, c.getString(a.refs.data(), a.refs.size(), text.pointers.data()), getCall(a.valueType), t,
                  warnings, &a.refs);
            for (std::size_t k = 0; k < a.slots.size(); ++k)
              text.texts[a.slots[k]] = text.pointers[k] != nullptr ? text.pointers[k] : "";
            break;
          }
          values.resize(a.refs.size());
          check(a.instance, readNumbers(c, a.valueType, a.refs, values.data(), scratch), getCall(a.valueType), t,
                warnings, &a.refs);
          for (std::size_t k = 0; k < a.slots.size(); ++k) slots[a.slots[k]] = values[k];
          break;
        case ExchangeAction::Type::setInputs:
          if (a.valueType == VariableType::string) {
            text.pointers.resize(a.refs.size());
            for (std::size_t k = 0; k < a.slots.size(); ++k) text.pointers[k] = text.texts[a.slots[k]].c_str();
            check(a.instance, c.setString(a.refs.data(), a.refs.size(), text.pointers.data()), setCall(a.valueType), t,
                  warnings, &a.refs);
            break;
          }
          values.resize(a.refs.size());
          for (std::size_t k = 0; k < a.slots.size(); ++k) values[k] = slots[a.slots[k]];
          check(a.instance, writeNumbers(c, a.valueType, a.refs, values.data(), scratch), setCall(a.valueType), t,
                warnings, &a.refs);
          break;
      }
      if (timed) timed->componentSeconds[local_[a.instance]] += since(start);
    }
  }

  // The island's recorded values at time t into step j of its history.
  void record(IslandRun& r, std::size_t j, double t) const {
    for (auto& b : r.records) {
      const auto start = options_.timeComponents ? Clock::now() : Clock::time_point{};
      Component& c = component(b.instance);
      if (b.type == VariableType::string) {
        r.pointers.assign(b.refs.size(), nullptr);
        check(b.instance, c.getString(b.refs.data(), b.refs.size(), r.pointers.data()), getCall(b.type), t, r.warnings,
              &b.refs, " for recording");
        for (std::size_t v = 0; v < b.refs.size(); ++v)
          r.texts[j * r.recordedTexts + b.offset + v] = r.pointers[v] != nullptr ? r.pointers[v] : "";
      } else {
        check(b.instance, readNumbers(c, b.type, b.refs, &r.history[j * r.recordedValues + b.offset], r.scratch),
              getCall(b.type), t, r.warnings, &b.refs, " for recording");
      }
      if (options_.timeComponents) r.componentSeconds[local_[b.instance]] += since(start);
    }
  }

  // The island's batch: for each step its doSteps, exchange and recorded values, on whichever
  // thread claimed it; it stops at its first failure.
  void stepIsland(IslandRun& r) const {
    const auto start = Clock::now();
    const bool timed = options_.timeComponents;
    const double h = d_.experiment().step;
    r.done = 0;
    r.warningsAfter.clear();
    try {
      for (; r.done < batch_; ++r.done) {
        const long long k = first_ + static_cast<long long>(r.done);
        const double t = timeAt(k), next = timeAt(k + 1);
        for (std::size_t i : r.island->instances) {
          const auto called = timed ? Clock::now() : Clock::time_point{};
          const Status s = component(i).doStep(t, h);
          if (timed) r.componentSeconds[local_[i]] += since(called);
          check(i, s, "doStep", t, r.warnings);
        }
        exchange(r.island->step, next, r.slots, r.textSlots, r.values, r.scratch, r.warnings, timed ? &r : nullptr);
        record(r, r.done, next);
        r.warningsAfter.push_back(r.warnings.size());
      }
    } catch (...) {
      r.failure = std::current_exception();
      r.warningsAfter.push_back(r.warnings.size());
    }
    if (r.done > 0) average(r.seconds, since(start) / static_cast<double>(r.done), r.done);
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

  // `first`: the first of a run of parallel batches, partitioned from the costs measured on one
  // thread.
  void stepInParallel(const std::function<void(unsigned)>& task, bool first) {
    if (!pool_)  // created when first used: a run that never uses it does not start a thread
      pool_ = std::make_unique<StepPool>(
          static_cast<unsigned>(std::min<std::size_t>(options_.threads, islands_.size())));
    std::vector<double> cost;
    for (const auto& r : islands_) cost.push_back(r.seconds);
    auto better = partitionIslands(cost, pool_->threads(), rowSeconds_);
    // An island moved to another thread finds none of its data in that core's cache (and frees
    // memory another thread allocated). Two equal rus6 loops, whose measured costs cross and would
    // swap threads at every partition, ran at 1.75x against 1.91x without repartitioning in a pair
    // of runs on the idle VM. Move only for a clear gain.
    if (first || partition_.empty() ||
        makespan(better, cost, rowSeconds_) < (1.0 - kMoveMargin) * makespan(partition_, cost, rowSeconds_))
      partition_ = std::move(better);
    for (auto& r : islands_) r.claimed.store(false, std::memory_order_relaxed);  // published by start()
    pool_->run(task);
  }

  // The rows of the `count` communication points from `first` on, from the islands' histories: at
  // each point, each island's warnings and then its failure, in island order, before the row.
  void emit(long long first, std::size_t count) {
    for (std::size_t j = 0; j < count; ++j) {
      for (auto& r : islands_) {
        for (std::size_t w = j == 0 ? 0 : r.warningsAfter[j - 1]; w < r.warningsAfter[j]; ++w)
          if (options_.warning) options_.warning(r.warnings[w]);
        if (r.failure && r.done == j) std::rethrow_exception(std::exchange(r.failure, nullptr));
      }
      for (const auto& r : islands_)
        for (const auto& b : r.records)
          for (std::size_t v = 0; v < b.refs.size(); ++v) {
            if (b.type == VariableType::string) {
              row_[b.columns[v]] = std::numeric_limits<double>::quiet_NaN();
              texts_[b.columns[v]] = r.texts[j * r.recordedTexts + b.offset + v];
            } else {
              row_[b.columns[v]] = r.history[j * r.recordedValues + b.offset + v];
            }
          }
      const long long point = first + static_cast<long long>(j);
      if (texts_.empty()) sink_.row(timeAt(point), row_);
      else sink_.rowWithTexts(timeAt(point), row_, texts_);
      if (point > 0 && options_.progress && 100 * point / steps_ != 100 * (point - 1) / steps_)
        options_.progress(static_cast<double>(point) / static_cast<double>(steps_));
    }
    for (auto& r : islands_) r.warnings.clear();
  }

  Diagram& d_;
  ResultSink& sink_;
  const RunOptions& options_;
  std::vector<double> slots_, row_, values_;  // initialization exchange and the row
  std::vector<std::string> texts_;            // the row's String values, if it records any
  TextSlots textSlots_;                       // of the initialization exchange
  TypedScratch scratch_;                      // of the initialization exchange
  std::vector<std::size_t> local_;            // instance -> its index in its island
  std::vector<IslandRun> islands_;
  std::unique_ptr<StepPool> pool_;
  std::vector<std::vector<std::size_t>> partition_;
  std::size_t longestBatch_ = 4096;
  double rowSeconds_ = 0.0;  // time per row on the master's thread, averaged
  long long steps_ = 0;      // of the run
  long long first_ = 0;      // the batch's first step
  std::size_t batch_ = 0;    // steps in the batch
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
