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
// of small components against a hand-over of microseconds on a VM, and tens of microseconds to wake
// a thread in the trial's first steps); the next stretch is then at least long enough that the whole
// trial's measured loss is kTrialLoss of its time (up to kLongestCostlyStretch steps), so that
// trying does not cost more than the choice saves.
// Plain means, of blocks of kCounted steps timed as a whole: the clock is read four times per
// stretch and trial (a read costs 40-70 ns on this VM, as much as a step of small components), and
// on a loaded machine a worker preempted in the middle of its island stalls the step for a time
// slice, which is a real cost of using it.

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
  ThreadChoice() = default;

  bool parallel() const noexcept { return trial_ ? !parallel_ : parallel_; }
  // Whether took() needs the clock after the next step (a counted block begins or ends there).
  bool timing() const noexcept { return count_ + 1 == blockStart() || count_ + 1 == length(); }
  // Called after every step, run as parallel() said, with the clock in seconds if timing() said so.
  void took(double clock);

 private:
  static constexpr int kCounted = kTrial - kSettle;

  int length() const noexcept { return trial_ ? kTrial : stretch_; }
  int blockStart() const noexcept { return trial_ ? kSettle : stretch_ - kCounted; }

  bool parallel_ = false;
  bool trial_ = false;
  int stretch_ = kTrial;
  int count_ = 0;            // steps of the stretch or trial done
  double start_ = 0.0;       // the clock when its counted block began
  double recent_ = 0.0;      // mean of the stretch's last kCounted steps
  double stretchEnd_ = 0.0;  // the clock when the stretch ended (the trial began)
};

}  // namespace mechsim::host
