// Effort hierarchy data and per-agent caps.
#include "manava/perspective/effort.h"

#include <gtest/gtest.h>

namespace manava::perspective {
namespace {

TEST(EffortHierarchy, DefaultFileHasTheThesisSpellingsInOrder) {
  const EffortHierarchy& h = defaultEffortHierarchy();
  const std::array<std::string, 6> see = {"No_Effort",  "Head",         "Head_Torso",
                                          "Whole_Body", "Displacement", "No_Possible_Known"};
  const std::array<std::string, 6> reach = {"No_Effort",  "Arm",          "Arm_Torso",
                                            "Whole_Body", "Displacement", "No_Possible_Known"};
  EXPECT_EQ(h.names[0], see);
  EXPECT_EQ(h.names[1], reach);
  int see_states = 0, reach_states = 0;
  for (const StateSpec& s : h.states) (s.ability == Ability::kSee ? see_states : reach_states)++;
  EXPECT_GE(see_states, 12);
  EXPECT_EQ(reach_states, 12);
  // Catalogue ordered by level within each ability (least effort relies on it).
  for (std::size_t i = 1; i < h.states.size(); ++i)
    if (h.states[i].ability == h.states[i - 1].ability) EXPECT_LE(h.states[i - 1].level, h.states[i].level);
}

TEST(EffortCaps, ParsesNamesAndRejectsUnknownWithLocation) {
  const EffortHierarchy& h = defaultEffortHierarchy();
  const EffortCapLevels c = parseEffortCaps(h, "bob", "Head_Torso", "Arm", {"s.yaml", 3, 5});
  EXPECT_EQ(c.see, Effort::kLimbTorso);
  EXPECT_EQ(c.reach, Effort::kLimb);
  EXPECT_EQ(parseEffortCaps(h, "bob", "", "", {}).see, Effort::kDisplacement);
  try {
    parseEffortCaps(h, "bob", "Arm", "Head", {"s.yaml", 3, 5});  // swapped names
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 2u);
    EXPECT_EQ(e.issues()[0].key, "bob.max_effort.see");
    EXPECT_EQ(e.issues()[0].where.line, 3);
    EXPECT_NE(e.issues()[0].expected.find("Head_Torso"), std::string::npos);
    EXPECT_EQ(e.issues()[1].key, "bob.max_effort.reach");
  }
}

}  // namespace
}  // namespace manava::perspective
