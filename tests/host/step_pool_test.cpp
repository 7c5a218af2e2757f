// StepPool: in every batch each thread runs the task at most once and the caller exactly once;
// workers woken from their spin and from blocking join; a worker that has not begun when the caller
// finishes is not waited for.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "mechsim/host/step_pool.hpp"

namespace mechsim::host {
namespace {

TEST(StepPool, EveryThreadJoinsWhenTheCallerWaitsForIt) {
  for (unsigned threads : {1u, 2u, 4u}) {
    StepPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    std::vector<std::atomic<int>> runs(threads);
    for (int batch = 0; batch < 40; ++batch) {
      std::atomic<unsigned> arrived{0};
      const std::function<void(unsigned)> task = [&](unsigned j) {
        runs[j].fetch_add(1);
        arrived.fetch_add(1);
        if (j == 0)  // the caller holds the batch open until every worker has joined it
          while (arrived.load() < threads) std::this_thread::yield();
      };
      if (batch % 10 == 9) {  // now and then long enough apart for the workers to block
        pool.rest();
        std::this_thread::sleep_for(StepPool::kSpin + std::chrono::milliseconds(2));
      }
      pool.run(task);
      for (unsigned j = 0; j < threads; ++j) ASSERT_EQ(runs[j].load(), batch + 1) << threads << " threads, thread " << j;
    }
  }
}

TEST(StepPool, LateWorkersSkipTheBatch) {
  StepPool pool(3);
  std::vector<std::atomic<int>> runs(3);
  constexpr int kBatches = 2000;
  const std::function<void(unsigned)> task = [&](unsigned j) { runs[j].fetch_add(1); };
  for (int batch = 0; batch < kBatches; ++batch) {
    pool.start(task);
    pool.finish();  // without waiting for anyone: workers that had not joined are closed out
    for (unsigned j = 1; j < 3; ++j) ASSERT_LE(runs[j].load(), batch + 1);
  }
  EXPECT_EQ(runs[0].load(), 0);  // the caller did not take part
}

}  // namespace
}  // namespace mechsim::host
