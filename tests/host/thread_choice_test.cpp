// ThreadChoice with synthetic step times: it moves to several threads when they are faster, stays
// on one when they are not (spending only its trials there), and counts stalls of a preempted
// worker against several threads.
#include <gtest/gtest.h>

#include "mechsim/host/thread_choice.hpp"

namespace mechsim::host {
namespace {

// Runs `steps` steps that take `serial` or `parallel` seconds (every 7th parallel one 100 times
// longer when `preempted`); returns how many ran on several threads.
int parallelSteps(int steps, double serial, double parallel, bool preempted = false) {
  ThreadChoice choice;
  int count = 0;
  for (int k = 0; k < steps; ++k) {
    const bool p = choice.parallel();
    count += p;
    double t = p ? parallel : serial;
    if (p && preempted && count % 7 == 0) t *= 100;
    choice.took(choice.timing() ? t : 0.0);
  }
  return count;
}

TEST(ThreadChoice, MovesToSeveralThreadsWhenTheyPay) {
  // One stretch of kTrial steps, then a trial that switches; afterwards only trials of one thread.
  const int steps = 10000;
  const int p = parallelSteps(steps, 10e-6, 6e-6);
  EXPECT_GT(p, steps * 98 / 100);
  // Every 7th step 100 times longer: 6 us on average becomes 91 us, worse than one thread.
  EXPECT_EQ(parallelSteps(steps, 10e-6, 6e-6, true), 9 * ThreadChoice::kTrial);
}

TEST(ThreadChoice, StaysOnOneThreadWhenSeveralDoNotPay) {
  // Trials of 16 after stretches of 16, 32, ..., 4096, then every 4096 steps: 9 trials in 10 000
  // steps (1.4 %).
  EXPECT_EQ(parallelSteps(10000, 1e-6, 2e-6), 9 * ThreadChoice::kTrial);
  // Within the margin (3 %) is not worth switching for either.
  EXPECT_EQ(parallelSteps(10000, 1e-6, 0.98e-6), 9 * ThreadChoice::kTrial);
}

}  // namespace
}  // namespace mechsim::host
