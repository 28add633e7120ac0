#include "manava/situation/fact_store.h"

#include <gtest/gtest.h>

namespace manava::situation {
namespace {

Assertion on(const std::string& s, const std::string& t) { return {s, "isOn", t, "", true}; }

TEST(FactStore, ReplaceGroupLogsOnlyRealChanges) {
  FactStore st;
  EXPECT_EQ(st.replaceGroup(kRobotOwner, "isOn", "tape", {on("tape", "table")}, 0.0), 1);
  EXPECT_EQ(st.replaceGroup(kRobotOwner, "isOn", "tape", {on("tape", "table")}, 0.1), 0);  // same: nothing
  EXPECT_EQ(st.replaceGroup(kRobotOwner, "isOn", "tape", {on("tape", "box")}, 0.5), 2);    // close + open
  ASSERT_EQ(st.changes().size(), 3u);
  EXPECT_FALSE(st.changes()[1].has_new);
  EXPECT_EQ(st.changes()[1].key.target, "table");
  EXPECT_DOUBLE_EQ(st.changes()[1].t, 0.5);
  const Fact* f = st.find(FactKey{kRobotOwner, "tape", "isOn", "box", ""});
  ASSERT_NE(f, nullptr);
  EXPECT_DOUBLE_EQ(f->since, 0.5);
  ASSERT_EQ(st.history().size(), 1u);
  EXPECT_DOUBLE_EQ(st.history()[0].until, 0.5);
}

TEST(FactStore, ValueChangeIsOneChangeWithOldAndNew) {
  FactStore st;
  st.replaceGroup(kRobotOwner, "hasPosture", "h", {{"h", "hasPosture", "", "", std::string("sitting")}}, 0.0);
  st.replaceGroup(kRobotOwner, "hasPosture", "h", {{"h", "hasPosture", "", "", std::string("standing")}}, 2.0);
  ASSERT_EQ(st.changes().size(), 2u);
  const Change& c = st.changes()[1];
  EXPECT_TRUE(c.had_old && c.has_new);
  EXPECT_EQ(valueText(c.old_value), "sitting");
  EXPECT_EQ(valueText(c.new_value), "standing");
}

TEST(FactStore, QueriesBySubjectPredicateOwnerAndTime) {
  FactStore st;
  st.replaceGroup(kRobotOwner, "isOn", "tape", {on("tape", "table")}, 0.0);
  st.replaceGroup(kRobotOwner, "isOn", "cup", {on("cup", "table")}, 0.0);
  st.replaceGroup("human2", "isOn", "tape", {on("tape", "table")}, 0.0);
  st.replaceGroup(kRobotOwner, "isOn", "tape", {on("tape", "box")}, 3.0);
  EXPECT_EQ(st.query({kRobotOwner, "tape", "", "", {}}).size(), 1u);
  EXPECT_EQ(st.query({"", "", "isOn", "table", {}}).size(), 2u);  // cup (robot) and tape (human2)
  EXPECT_EQ(st.query({"human2", "", "", "", {}}).size(), 1u);
  const auto then = st.query({kRobotOwner, "tape", "", "", 1.0});
  ASSERT_EQ(then.size(), 1u);
  EXPECT_EQ(then[0].key.target, "table");
  EXPECT_DOUBLE_EQ(then[0].until, 3.0);
  const auto now = st.query({kRobotOwner, "tape", "", "", 3.0});
  ASSERT_EQ(now.size(), 1u);
  EXPECT_EQ(now[0].key.target, "box");
  EXPECT_TRUE(st.query({kRobotOwner, "tape", "", "", -1.0}).empty());
}

}  // namespace
}  // namespace manava::situation
