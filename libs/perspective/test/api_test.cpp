// Public API guarantees other layers rely on: const queries do not grow memory, every reaching hand
// is reported nearest first.
#include <gtest/gtest.h>

#include "manava/perspective/perspective_engine.h"
#include "test_util.h"

namespace manava::perspective {
namespace {

// Issue 15: map(hand = -1) used to push a fresh union into a deque on every call.
TEST(Api, ConstMapQueriesDoNotGrowMemory) {
  const world::Scene s = test::dataScene("table-two-humans-pr2.yaml");
  PerspectiveEngine e(s);
  e.computeAll();
  const AgentId a(0);
  const Bitset* first = &e.map(a, Ability::kReach, Effort::kLimb);
  const Bitset* state = e.stateMap(a, Ability::kReach, "C");
  ASSERT_NE(state, nullptr);
  const std::size_t after_first = e.cachedUnionCount();
  for (int i = 0; i < 1000; ++i) {
    EXPECT_EQ(&e.map(a, Ability::kReach, Effort::kLimb), first);
    EXPECT_EQ(e.stateMap(a, Ability::kReach, "C"), state);
    if (HasFailure()) return;
  }
  EXPECT_EQ(e.cachedUnionCount(), after_first);
  // Bounded by agents x (levels + reach states) whatever the calls.
  for (const AgentPerspective& ap : e.agents())
    for (int L = 0; L < 6; ++L) (void)e.map(ap.agent, Ability::kReach, Effort(L));
  std::size_t bound = 0;
  for (const AgentPerspective& ap : e.agents()) bound += kMapLevels + ap.reach_states.size();
  EXPECT_LE(e.cachedUnionCount(), bound);
  // The union is the union of the hands.
  Bitset u = e.map(a, Ability::kReach, Effort::kLimb, 0);
  u |= e.map(a, Ability::kReach, Effort::kLimb, 1);
  EXPECT_TRUE(u == *first);
}

}  // namespace
}  // namespace manava::perspective
