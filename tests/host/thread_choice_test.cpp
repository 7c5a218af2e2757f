// ThreadChoice with synthetic step times: it moves to several threads when they are faster, stays
// on one when they are not (spending only its trials there), and counts stalls of a preempted
// worker against several threads.
#include <gtest/gtest.h>

#include "mechsim/host/thread_choice.hpp"

namespace mechsim::host {
namespace {

// Runs `steps` steps that take `serial` or `parallel` seconds (every 7th parallel one 100 times
// longer when `preempted`); returns how many ran on several threads, and their total time in
// `seconds` if given.
int parallelSteps(int steps, double serial, double parallel, bool preempted = false, double* seconds = nullptr) {
  ThreadChoice choice;
  int count = 0;
  double total = 0.0;
  for (int k = 0; k < steps; ++k) {
    const bool p = choice.parallel();
    count += p;
    double t = p ? parallel : serial;
    if (p && preempted && count % 7 == 0) t *= 100;
    total += t;
    choice.took(choice.timing() ? total : 0.0);
  }
  if (seconds != nullptr) *seconds = total;
  return count;
}

TEST(ThreadChoice, MovesToSeveralThreadsWhenTheyPay) {
  // One stretch of kTrial steps, then a trial that switches; afterwards only trials of one thread.
  const int steps = 10000;
  const int p = parallelSteps(steps, 10e-6, 6e-6);
  EXPECT_GT(p, steps * 98 / 100);
  // Every 7th step 100 times longer: 6 us on average becomes 91 us, worse than one thread; the
  // trials cost 9 times a step, so stretches are long (over 10 000 steps) after the first trials.
  const int preempted = parallelSteps(steps, 10e-6, 6e-6, true);
  EXPECT_GE(preempted, ThreadChoice::kTrial);
  EXPECT_LE(preempted, 3 * ThreadChoice::kTrial);
}

TEST(ThreadChoice, StaysOnOneThreadWhenSeveralDoNotPay) {
  // Twice as slow: a trial costs 16 steps, so the stretch after the first is 16 / kTrialLoss =
  // 3200 steps, then 4096: trials after 16, 3232 and 7344 steps in 10 000.
  EXPECT_EQ(parallelSteps(10000, 1e-6, 2e-6), 3 * ThreadChoice::kTrial);
  // Within the margin (3 %) is not worth switching for either: stretches of 16, 32, ..., 4096, then
  // every 4096 steps, 9 trials in 10 000 steps (1.4 %).
  EXPECT_EQ(parallelSteps(10000, 1e-6, 0.98e-6), 9 * ThreadChoice::kTrial);
}

TEST(ThreadChoice, CostlyTrialsStayWithinTheirShareOfTheRun) {
  // A 0.1 us step of small components against 2 us for the hand-over to a second thread: with
  // stretches of 4096 steps the trials alone would cost 16 * 1.9 / 409.6 = 7.4 % of the run; the
  // choice keeps them near kTrialLoss (0.5 %; the first trial comes after only 16 steps).
  const int steps = 1000000;
  double seconds = 0.0;
  parallelSteps(steps, 0.1e-6, 2e-6, false, &seconds);
  EXPECT_LT(seconds, (1.0 + 2 * ThreadChoice::kTrialLoss) * steps * 0.1e-6);
}

}  // namespace
}  // namespace mechsim::host
