#pragma once
// Whether the master runs its next batch of communication steps on one thread or on several,
// decided from measured times rather than predicted: a second thread pays only when the islands'
// work is large against the hand-over (about a microsecond between spinning threads, tens of
// microseconds when a sleeping thread must be woken), and both depend on the machine and its load.
// The master alternates a stretch of batches in the chosen mode with a trial of kTrial batches in
// the other (the first kSettle of them, which may wake a thread, are not counted) and switches when
// the trial's steps took less than (1 - kMargin) of the time per step of the stretch's last
// kStretchCounted batches but its slowest (a longer span than the trial's, and without the one
// batch in which a vCPU was taken away for a few milliseconds, so that a single stall does not make
// the mode that pays look worse than a trial). A trial that
// does not switch doubles the next stretch, up to kLongestStretch, so a run that does not gain from
// a second thread spends a few percent of its first batches and well under one percent of later
// ones trying. Where a trial's batches cost many times the
// stretch's (a short run of small components against the hand-over), the next stretch is at least
// long enough that the whole trial's measured loss is kTrialLoss of its time (up to
// kLongestCostlyStretch batches), so that trying does not cost more than the choice saves.
// Plain means over the counted batches, timed as a whole: on a loaded machine a worker preempted in
// the middle of its islands stalls a batch for a time slice, which is a real cost of using it.

#include <algorithm>
#include <utility>

namespace mechsim::host {

class ThreadChoice {
 public:
  static constexpr int kTrial = 6;
  static constexpr int kSettle = 1;
  static constexpr int kStretchCounted = 16;
  static constexpr int kFirstStretch = 32;
  static constexpr int kLongestStretch = 1024;
  static constexpr double kMargin = 0.03;
  static constexpr double kTrialLoss = 0.005;
  static constexpr int kLongestCostlyStretch = 1 << 20;

  // Starts on one thread, for one trial's length, then tries several.
  ThreadChoice() = default;

  bool parallel() const noexcept { return trial_ ? !parallel_ : parallel_; }
  // Called after every batch, run as parallel() said, with the clock in seconds and its steps.
  void took(double clock, long long steps);

 private:
  int length() const noexcept { return trial_ ? kTrial : stretch_; }
  int blockStart() const noexcept { return trial_ ? kSettle : std::max(kSettle, stretch_ - kStretchCounted); }

  bool parallel_ = false;
  bool trial_ = false;
  int stretch_ = kTrial;
  int count_ = 0;              // batches of the stretch or trial done
  double start_ = 0.0;         // the clock when its counted block began
  double last_ = 0.0;          // the clock after the last batch
  std::pair<double, long long> slowest_;  // the counted block's slowest batch: seconds, steps
  long long counted_ = 0;      // steps of the counted block so far
  long long all_ = 0;          // steps of the stretch or trial so far
  double recent_ = 0.0;        // time per step of the stretch's counted block
  double stretchBatch_ = 0.0;  // its steps per batch
  double stretchEnd_ = 0.0;    // the clock when the stretch ended (the trial began)
};

}  // namespace mechsim::host
