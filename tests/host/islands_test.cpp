// findIslands on a diagram of three parts: which instances, and that the islands' step actions are
// exactly the plan's, in its order, with slots of their own.
#include <gtest/gtest.h>

#include <map>

#include "host_test_support.hpp"
#include "mechsim/host/diagram.hpp"
#include "mechsim/host/scenario.hpp"

namespace mechsim::host::test {
namespace {

TEST(Islands, PartsNoConnectionJoins) {
  // {src, g1, g2} (a chain), {x, g3} (a loop), {lone}: instances 0..5 in file order.
  const Diagram d = Diagram::build(parseScenario("experiment: {stop: 1, step: 0.5}\n"
                                                 "components:\n"
                                                 "  - {name: src, kind: fixture.source}\n"
                                                 "  - {name: x, kind: fixture.integrator}\n"
                                                 "  - {name: g1, kind: fixture.gain}\n"
                                                 "  - {name: lone, kind: fixture.busy}\n"
                                                 "  - {name: g3, kind: fixture.gain}\n"
                                                 "  - {name: g2, kind: fixture.gain}\n"
                                                 "connections: [src.out -> g1.in, g1.y0 -> g2.u1, x.x -> g3.u0, g3.y0 -> x.u]\n",
                                                 "islands.yaml"),
                                   fixturePlugins());
  const auto& islands = d.islands();
  ASSERT_EQ(islands.size(), 3u);
  EXPECT_EQ(islands[0].instances, (std::vector<std::size_t>{0, 2, 5}));
  EXPECT_EQ(islands[1].instances, (std::vector<std::size_t>{1, 4}));
  EXPECT_EQ(islands[2].instances, (std::vector<std::size_t>{3}));
  EXPECT_TRUE(islands[2].step.empty());

  // Merged back in plan order, the islands' actions are the plan's, with the slots renamed one to
  // one; within an island a slot is read only after the getOutputs that writes it.
  std::map<std::size_t, std::size_t> islandOf;
  for (std::size_t n = 0; n < islands.size(); ++n)
    for (std::size_t i : islands[n].instances) islandOf[i] = n;
  std::vector<std::size_t> next(islands.size(), 0);
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> renamed;  // (island, local) -> plan slot
  std::size_t slots = 0;
  for (const auto& a : d.plan().step) {
    const std::size_t n = islandOf.at(a.instance);
    ASSERT_LT(next[n], islands[n].step.size());
    const ExchangeAction& b = islands[n].step[next[n]++];
    EXPECT_EQ(b.type, a.type);
    EXPECT_EQ(b.instance, a.instance);
    EXPECT_EQ(b.refs, a.refs);
    ASSERT_EQ(b.slots.size(), a.slots.size());
    for (std::size_t k = 0; k < a.slots.size(); ++k) {
      ASSERT_LT(b.slots[k], islands[n].slotCount);
      const auto [it, added] = renamed.emplace(std::make_pair(n, b.slots[k]), a.slots[k]);
      EXPECT_EQ(it->second, a.slots[k]);
      if (added) {
        EXPECT_EQ(a.type, ExchangeAction::Type::getOutputs) << "slot read before it is written";
      }
    }
  }
  for (std::size_t n = 0; n < islands.size(); ++n) {
    EXPECT_EQ(next[n], islands[n].step.size());
    slots += islands[n].slotCount;
  }
  EXPECT_EQ(slots, d.plan().slotCount);
  EXPECT_EQ(islands[0].slotCount, 3u);  // src.y0, src.y1, g1.y0
  EXPECT_EQ(islands[1].slotCount, 2u);  // x.x, g3.y0
}

}  // namespace
}  // namespace mechsim::host::test
