#include "mechsim/host/thread_choice.hpp"

#include <algorithm>
#include <utility>

namespace mechsim::host {

void ThreadChoice::took(double clock, long long steps) {
  ++count_;
  all_ += steps;
  const double seconds = clock - last_;
  last_ = clock;
  if (count_ == blockStart()) {
    start_ = clock;
    counted_ = 0;
    slowest_ = {0.0, 0};
    return;
  }
  if (count_ > blockStart()) {
    counted_ += steps;
    if (seconds > slowest_.first) slowest_ = {seconds, steps};
  }
  if (count_ < length()) return;
  const double perStep = (clock - start_) / static_cast<double>(std::max(counted_, 1LL));
  const auto trialSteps = static_cast<double>(std::exchange(all_, 0));
  count_ = 0;
  if (!trial_) {
    // Without its slowest batch: one stall, a vCPU taken away for a few milliseconds, must not
    // make the mode that pays look worse than the trial; stalls that recur still count.
    recent_ = counted_ > slowest_.second
                  ? (clock - start_ - slowest_.first) / static_cast<double>(counted_ - slowest_.second)
                  : perStep;
    stretchBatch_ = static_cast<double>(counted_) / (length() - blockStart());
    stretchEnd_ = clock;
    trial_ = true;
    return;
  }
  trial_ = false;
  if (perStep < (1.0 - kMargin) * recent_) {
    parallel_ = !parallel_;
    stretch_ = kFirstStretch;
  } else {
    // The whole trial, waking a thread included, cost `lost` more than its steps would have in the
    // stretch's mode; a stretch of `paid` steps (in batches as long as the last stretch's) makes
    // that kTrialLoss.
    const double lost = clock - stretchEnd_ - trialSteps * recent_;
    const double paid = recent_ > 0.0 ? lost / (kTrialLoss * recent_) / std::max(stretchBatch_, 1.0) : 0.0;
    stretch_ = std::max(std::min(2 * stretch_, kLongestStretch),
                        static_cast<int>(std::min(paid, static_cast<double>(kLongestCostlyStretch))));
  }
}

}  // namespace mechsim::host
