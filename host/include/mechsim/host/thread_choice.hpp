#pragma once
// Whether the master runs the next communication step on one thread or on several, decided from
// measured step times rather than predicted: a second thread pays only when the islands' work per
// step is large against the hand-over (a few microseconds, more when a sleeping thread must be
// woken), and both depend on the machine and its load. The master alternates a stretch in the chosen
// mode with a trial of kTrial steps in the other (the first kSettle of them, which may wake a thread,
// are not counted) and switches when the trial's steps took less than (1 - kMargin) of the
// stretch's last ones. A trial that does not switch doubles the next stretch, up to kLongestStretch,
// so a run that does not gain from a second thread spends about 1.5 % of its first 10 000 steps and
// under 0.4 % of later ones trying. A trial's steps can cost many times the stretch's (a 0.1 us step
// of small components against a hand-over of microseconds on a VM); the next stretch is then at
// least long enough that the trial's measured loss is kTrialLoss of its time (up to
// kLongestCostlyStretch steps), so that trying does not cost more than the choice saves.
// Plain means: on a loaded machine a worker preempted in the middle of its island stalls the step
// for a time slice, and that is a real cost of using it.
#include <cstddef>
#include <vector>

namespace mechsim::host {

class ThreadChoice {
 public:
  static constexpr int kTrial = 16;
  static constexpr int kSettle = 2;
  static constexpr int kFirstStretch = 64;
  static constexpr int kLongestStretch = 4096;
  static constexpr double kMargin = 0.03;
  static constexpr double kTrialLoss = 0.005;
  static constexpr int kLongestCostlyStretch = 1 << 20;

  // Starts on one thread, for one trial's length, then tries several.
  ThreadChoice();

  bool parallel() const noexcept { return trial_ ? !parallel_ : parallel_; }
  // Whether the next step's time counts (a trial, or the end of a stretch): other steps need no
  // clock reads.
  bool timing() const noexcept { return trial_ || count_ + static_cast<int>(kCounted) >= stretch_; }
  // Called after every step, run as parallel() said, with its wall time if timing() said so.
  void took(double seconds);

 private:
  static constexpr std::size_t kCounted = kTrial - kSettle;
  static double mean(const std::vector<double>& samples);

  bool parallel_ = false;
  bool trial_ = false;
  int stretch_ = kTrial;
  int count_ = 0;
  std::vector<double> recent_, tried_;  // the stretch's last kCounted steps, the trial's counted ones
};

}  // namespace mechsim::host
