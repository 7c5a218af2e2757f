// StepPool runs every index exactly once per batch, on any number of threads, batch after batch.
#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include "mechsim/host/step_pool.hpp"

namespace mechsim::host {
namespace {

TEST(StepPool, RunsEveryIndexOnceInEveryBatch) {
  for (unsigned threads : {1u, 2u, 4u}) {
    StepPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (std::size_t count : {0u, 1u, 2u, 7u, 64u}) {
      for (int batch = 0; batch < 20; ++batch) {
        std::vector<std::atomic<int>> hits(count);
        pool.run(count, [&](std::size_t i) { hits[i].fetch_add(1); });
        for (std::size_t i = 0; i < count; ++i)
          ASSERT_EQ(hits[i].load(), 1) << threads << " threads, count " << count << ", index " << i;
      }
    }
  }
}

}  // namespace
}  // namespace mechsim::host
