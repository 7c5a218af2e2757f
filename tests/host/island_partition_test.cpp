// partitionIslands follows Graham's LPT rule; the expected lists are worked out by hand.
#include <gtest/gtest.h>

#include "mechsim/host/island_partition.hpp"

namespace mechsim::host {
namespace {

using Lists = std::vector<std::vector<std::size_t>>;

TEST(IslandPartition, LongestFirstToTheLeastLoadedThread) {
  // 5 -> T0, 4 -> T1, 3 -> T1 (4 < 5), 3 -> T0 (5 < 7), 3 -> T1 (7 < 8): loads 8 and 10. The
  // optimum is 9 ({5, 4}, {3, 3, 3}): LPT's classic counterexample, within its 4/3 bound.
  EXPECT_EQ(partitionIslands({3, 5, 3, 4, 3}, 2), (Lists{{1, 2}, {3, 0, 4}}));
  // Two islands on two threads: one each, the heavier on the caller.
  EXPECT_EQ(partitionIslands({1, 7}, 2), (Lists{{1}, {0}}));
  // More threads than islands: the rest get nothing.
  EXPECT_EQ(partitionIslands({2, 1}, 3), (Lists{{0}, {1}, {}}));
}

TEST(IslandPartition, CallerWorkCountsOnThreadZero) {
  // The caller's 5 units of recording: both islands of 1 go to the worker (0 < 5, then 1 < 5).
  EXPECT_EQ(partitionIslands({1, 1}, 2, 5.0), (Lists{{}, {0, 1}}));
  // 3 -> T1, then 2 -> T0 (1 < 3).
  EXPECT_EQ(partitionIslands({3, 2}, 2, 1.0), (Lists{{1}, {0}}));
}

TEST(IslandPartition, MakespanIsTheMostLoadedThread) {
  // {5, 3} = 8 with the caller's 1 is 9 against {4, 3, 3} = 10.
  EXPECT_EQ(makespan(Lists{{1, 2}, {3, 0, 4}}, {3, 5, 3, 4, 3}, 1.0), 10.0);
  EXPECT_EQ(makespan(Lists{{1, 2}, {3, 0, 4}}, {3, 5, 3, 4, 3}, 3.0), 11.0);
  EXPECT_EQ(makespan(Lists{{}, {}}, {}, 2.0), 2.0);
}

}  // namespace
}  // namespace mechsim::host
