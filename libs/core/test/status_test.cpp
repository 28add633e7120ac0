#include "manava/core/status.h"

#include <gtest/gtest.h>

namespace manava {
namespace {

TEST(Status, SpellingsRoundTripAndAreDistinct) {
  const Status all[] = {Status::kExact,      Status::kApproximate, Status::kInvalidStart, Status::kInvalidGoal,
                        Status::kInfeasible, Status::kTimeout,     Status::kInvalidInput};
  for (Status a : all) {
    ASSERT_EQ(statusFromString(toString(a)), a) << toString(a);
    for (Status b : all) {
      if (a != b) EXPECT_NE(toString(a), toString(b));
    }
  }
  EXPECT_FALSE(statusFromString("ok").has_value());
  EXPECT_FALSE(statusFromString("").has_value());
}

TEST(Status, ExitCodesSeparateBadRequestsFromNoSolution) {
  EXPECT_EQ(exitCode(Status::kExact), 0);
  EXPECT_EQ(exitCode(Status::kApproximate), 0);
  EXPECT_EQ(exitCode(Status::kInvalidStart), 2);
  EXPECT_EQ(exitCode(Status::kInvalidGoal), 2);
  EXPECT_EQ(exitCode(Status::kInvalidInput), 2);
  EXPECT_EQ(exitCode(Status::kInfeasible), 1);
  EXPECT_EQ(exitCode(Status::kTimeout), 1);
  EXPECT_TRUE(hasSolution(Status::kApproximate));
  EXPECT_FALSE(hasSolution(Status::kTimeout));
}

TEST(Status, OutcomeSummaryNamesTheFirstFailure) {
  Outcome o{Status::kInfeasible, {}};
  EXPECT_FALSE(o.ok());
  EXPECT_EQ(o.summary(), "infeasible");
  o.failures.push_back({"place", "reach(cleo)", {{"in", 412}, {"out", 0}}, "0 of 412 cells"});
  o.failures.push_back({"grasps", "", {}, "later"});
  EXPECT_EQ(o.summary(), "place [reach(cleo)]: 0 of 412 cells");
  EXPECT_EQ(o.failures[1].format(), "grasps: later");
}

}  // namespace
}  // namespace manava
