// ThreadChoice with synthetic batch times: it moves to several threads when they are faster, stays
// on one when they are not (spending only its trials there), compares time per step whatever the
// batches' lengths, and counts stalls of a preempted worker against several threads.
#include <gtest/gtest.h>

#include "mechsim/host/thread_choice.hpp"

namespace mechsim::host {
namespace {

// Runs batches until `steps` steps have run: `serialBatch` steps of `serial` seconds each on one
// thread, `parallelBatch` steps of `parallel` seconds on several (every 7th parallel batch 100 times
// longer when `preempted`, and the `stallAt`th one if given); returns how many steps ran on several
// threads, and the total time in `seconds` if given.
long long parallelSteps(long long steps, double serial, double parallel, bool preempted = false,
                        double* seconds = nullptr, long long serialBatch = 1, long long parallelBatch = 1,
                        long long stallAt = -1) {
  ThreadChoice choice;
  long long count = 0, batches = 0;
  double total = 0.0;
  for (long long k = 0; k < steps;) {
    const bool p = choice.parallel();
    const long long n = p ? parallelBatch : serialBatch;
    double t = static_cast<double>(n) * (p ? parallel : serial);
    if (p && ((++batches % 7 == 0 && preempted) || batches == stallAt)) t *= 100;
    count += p ? n : 0;
    total += t;
    k += n;
    choice.took(total, n);
  }
  if (seconds != nullptr) *seconds = total;
  return count;
}

TEST(ThreadChoice, MovesToSeveralThreadsWhenTheyPay) {
  // One stretch of kTrial batches, then a trial that switches; afterwards only trials of one thread.
  const long long steps = 10000;
  EXPECT_GT(parallelSteps(steps, 10e-6, 6e-6), steps * 98 / 100);
  // Every 7th batch 100 times longer: 6 us on average becomes 91 us, worse than one thread. The
  // first trial has no stalled batch and switches; the stretch of kFirstStretch batches has more
  // than one, so the next trial switches back, and the one after that loses by so much that the
  // stretches that follow are longer than the run.
  const long long preempted = parallelSteps(steps, 10e-6, 6e-6, true);
  EXPECT_GE(preempted, ThreadChoice::kTrial);
  EXPECT_LE(preempted, 2 * ThreadChoice::kTrial + ThreadChoice::kFirstStretch);
}

TEST(ThreadChoice, OneStallDoesNotSendTheRunBackToOneThread) {
  // The 30th parallel batch, among the last kStretchCounted of the first stretch, 100 times longer:
  // with it the stretch's mean is 43 us, worse than one thread's 10 us; without its slowest batch 6.
  // It costs no steps on one thread beyond the trials (a switch would cost kFirstStretch batches).
  const long long steps = 10000;
  EXPECT_GE(parallelSteps(steps, 10e-6, 6e-6, false, nullptr, 1, 1, 30), parallelSteps(steps, 10e-6, 6e-6) - 1);
}

TEST(ThreadChoice, StaysOnOneThreadWhenSeveralDoNotPay) {
  // Twice as slow: a trial loses kTrial steps of 1 us, so the stretches that follow are
  // kTrial / kTrialLoss = 1200 batches: trials after 6, 1212, 2418, ... steps, 9 in 10 000.
  EXPECT_EQ(parallelSteps(10000, 1e-6, 2e-6), 9 * ThreadChoice::kTrial);
  // Within the margin (3 %) is not worth switching for either: stretches of 12, 24, ..., 768, then
  // 1024, 16 trials in 10 000 steps (1 %).
  EXPECT_EQ(parallelSteps(10000, 1e-6, 0.98e-6), 16 * ThreadChoice::kTrial);
}

TEST(ThreadChoice, ComparesTimePerStepOfBatchesOfAnyLength) {
  // The master's parallel batches are longer than its serial ones: 64 steps of 6 us against
  // single steps of 10 us are faster per step, though each batch takes 38 times as long.
  const long long steps = 100000;
  EXPECT_GT(parallelSteps(steps, 10e-6, 6e-6, false, nullptr, 1, 64), steps * 98 / 100);
  // And 64 steps of 12 us are slower than single ones of 10 us: the trials' 384 steps each lose
  // 0.77 ms, so the stretches that follow are long enough (15 360 single steps) to keep the loss
  // near kTrialLoss.
  double seconds = 0.0;
  parallelSteps(steps, 10e-6, 12e-6, false, &seconds, 1, 64);
  EXPECT_LT(seconds, (1.0 + 2 * ThreadChoice::kTrialLoss) * static_cast<double>(steps) * 10e-6);
}

TEST(ThreadChoice, CostlyTrialsStayWithinTheirShareOfTheRun) {
  // A 0.1 us step of small components against 2 us for the hand-over to a second thread: with
  // stretches of 1024 batches the trials alone would cost 6 * 1.9 / 102.4 = 11 % of the run; the
  // choice keeps them near kTrialLoss (0.5 %; the first trial comes after only 6 steps).
  const long long steps = 1000000;
  double seconds = 0.0;
  parallelSteps(steps, 0.1e-6, 2e-6, false, &seconds);
  EXPECT_LT(seconds, (1.0 + 2 * ThreadChoice::kTrialLoss) * static_cast<double>(steps) * 0.1e-6);
}

}  // namespace
}  // namespace mechsim::host
