#include "mechsim/host/thread_choice.hpp"

#include <algorithm>

namespace mechsim::host {

void ThreadChoice::took(double clock) {
  ++count_;
  if (count_ == blockStart()) start_ = clock;
  if (count_ < length()) return;
  const double mean = (clock - start_) / kCounted;
  count_ = 0;
  if (!trial_) {
    recent_ = mean;
    stretchEnd_ = clock;
    trial_ = true;
    return;
  }
  trial_ = false;
  if (mean < (1.0 - kMargin) * recent_) {
    parallel_ = !parallel_;
    stretch_ = kFirstStretch;
  } else {
    // The whole trial, waking a thread included, cost `lost` more than the stretch's steps would
    // have; a stretch of `paid` steps makes that kTrialLoss.
    const double lost = clock - stretchEnd_ - kTrial * recent_;
    const double paid = recent_ > 0.0 ? lost / (kTrialLoss * recent_) : 0.0;
    stretch_ = std::max(std::min(2 * stretch_, kLongestStretch),
                        static_cast<int>(std::min(paid, static_cast<double>(kLongestCostlyStretch))));
  }
}

}  // namespace mechsim::host
