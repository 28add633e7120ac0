// B6-style agreement (slow: the reference order runs IK on every candidate): the staged search and
// the unstaged reference give the same verdict and the same plan on a small discrete instance.
#include <gtest/gtest.h>

#include "scenario_fixture.h"

namespace manava::manipulation {
namespace {

TEST(PlannerSlow, StagedAndNaiveOrdersAgree) {
  // B6-style agreement: the reference runs every check in another order without caches; the
  // verdict and the plan must be the same (the search order over candidates is the same).
  // A small discrete instance (few places, a coarse orientation grid) keeps the uncached
  // reference quick.
  Fixture f(defaultScene());
  PlannerParams small = defaultPlannerParams();
  small.search.max_places = 3;
  small.search.orientation_step = deg2rad(120);
  for (TaskType t : {TaskType::kShow, TaskType::kHideAway}) {
    PlanRequest req = f.request(t, "bottle", "pr2", "human1");
    req.deadline_ms = 300000;  // the reference order is slow by design; a shared machine must not cut it
    const Plan a = planTask(*f.engine, req, defaultTaskSet(), small);
    req.naive_order = true;
    const Plan b = planTask(*f.engine, req, defaultTaskSet(), small);
    EXPECT_EQ(a.outcome.ok(), b.outcome.ok())
        << taskName(t) << ": " << a.outcome.summary() << " | " << b.outcome.summary();
    if (!a.outcome.ok() || !b.outcome.ok()) continue;
    EXPECT_EQ(a.grasp_id, b.grasp_id) << taskName(t);
    EXPECT_EQ(a.arm, b.arm);
    EXPECT_LT((a.X_WO.matrix() - b.X_WO.matrix()).cwiseAbs().maxCoeff(), 1e-12) << taskName(t);
  }
}

}  // namespace
}  // namespace manava::manipulation
