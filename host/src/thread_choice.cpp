#include "mechsim/host/thread_choice.hpp"

#include <algorithm>
#include <numeric>

namespace mechsim::host {

ThreadChoice::ThreadChoice() {
  recent_.reserve(kCounted);
  tried_.reserve(kCounted);
}

void ThreadChoice::took(double seconds) {
  ++count_;
  if (!trial_) {
    if (count_ + static_cast<int>(kCounted) > stretch_) recent_.push_back(seconds);
    if (count_ < stretch_) return;
    trial_ = true;
    count_ = 0;
    return;
  }
  if (count_ > kSettle) tried_.push_back(seconds);
  if (count_ < kTrial) return;
  const double tried = mean(tried_), recent = mean(recent_);
  if (tried < (1.0 - kMargin) * recent) {
    parallel_ = !parallel_;
    stretch_ = kFirstStretch;
  } else {
    // The trial cost kTrial * (tried - recent); a stretch of `paid` steps makes that kTrialLoss.
    const double paid = recent > 0.0 ? kTrial * (tried / recent - 1.0) / kTrialLoss : 0.0;
    stretch_ = std::max(std::min(2 * stretch_, kLongestStretch),
                        static_cast<int>(std::min(paid, static_cast<double>(kLongestCostlyStretch))));
  }
  trial_ = false;
  count_ = 0;
  recent_.clear();
  tried_.clear();
}

double ThreadChoice::mean(const std::vector<double>& samples) {
  return std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(samples.size());
}

}  // namespace mechsim::host
