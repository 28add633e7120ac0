// Scenario tests of the ch. 7 planner on bundled scenes; every result is re-checked by the
// independent checkers of checkers.h (world layer only), not by the planner's own stages.
#include <gtest/gtest.h>

#include "checkers.h"
#include "manava/core/file_io.h"
#include "manava/manipulation/plan_json.h"
#include "manava/world/collision.h"
#include "manava/world/scene_loader.h"
#include "scenario_fixture.h"

namespace manava::manipulation {
namespace {

using perspective::Ability;
using perspective::Effort;

/// Independent reach check from the human model alone: the object's centre lies within an arm's
/// length of a shoulder as it is now (Arm) or as the torso's forward lean can carry it (Arm_Torso
/// and above: the shoulder swings about the lean joint up to its limit), plus the cooperative growth.
bool humanReaches(const Fixture& f, const PlanRequest& req, const Plan& plan, double grow) {
  const world::Agent& h = f.scene.agent(req.target);
  const world::AgentSemantics& sem = h.model->semantics;
  const Vec3 c = plan.X_WO.translation();
  double swing = 0.0;
  Vec3 pivot = Vec3::Zero();
  if (plan.human_effort.reach >= Effort::kLimbTorso && sem.torso_lean >= 0) {
    const world::Joint& lean = h.model->kinematics.joints[static_cast<std::size_t>(sem.torso_lean)];
    pivot = h.X_WL[static_cast<std::size_t>(lean.child_link)].translation();
    swing = lean.upper;
  }
  for (const world::Arm& arm : sem.arms) {
    const Vec3 sh = h.X_WL[static_cast<std::size_t>(arm.shoulder_link)].translation();
    // Farthest forward displacement of the shoulder by the lean: chord of the swing about the pivot.
    const double move = swing > 0 ? 2.0 * (sh - pivot).norm() * std::sin(0.5 * swing) : 0.0;
    if ((sh - c).norm() <= arm.reach_length + move + grow + 1e-6) return true;
  }
  return false;
}

TEST(Planner, GiveOnTheDefaultSceneIsReachableVisibleAndCollisionFree) {
  Fixture f(defaultScene());
  const PlanRequest req = f.request(TaskType::kGive, "bottle", "pr2", "human1");
  const Plan plan = planTask(*f.engine, req);
  ASSERT_TRUE(plan.outcome.ok()) << plan.outcome.summary();
  EXPECT_EQ(check::trajectoryCollision(f.scene, req, plan, 0.01), "");
  const double vis = check::visibleFraction(f.scene, req, plan, true);
  EXPECT_GE(vis, 0.85) << "planner said " << plan.visibility;
  EXPECT_NEAR(vis, plan.visibility, 0.1);
  EXPECT_TRUE(humanReaches(f, req, plan, 0.25));
  // Named trajectory segments of a give, with increasing times.
  std::vector<std::string> names;
  for (const auto& s : plan.trajectories) {
    names.push_back(s.name);
    for (std::size_t i = 1; i < s.t.size(); ++i) EXPECT_GE(s.t[i], s.t[i - 1]);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"reach", "grasp", "lift", "carry", "hold"}));
  // The grasp configuration really puts the tool at the grasp on the bottle where it stands.
  std::vector<Pose> X;
  const world::Agent& r = f.scene.agent(req.performer);
  world::forwardKinematics(r.model->kinematics, r.X_WB, plan.q_grasp, X);
  const Pose X_WT = X[static_cast<std::size_t>(r.model->semantics.arms[static_cast<std::size_t>(plan.arm)].hand_link)];
  const Pose want =
      f.scene.entity(req.object).X_WE * affordance::handLinkPose(objectDatabase().hand("pr2"), plan.grasp);
  EXPECT_LT((X_WT.translation() - want.translation()).norm(), 0.005);
}

TEST(Planner, GiveLeavesRoomForTheHumansHand) {
  // Fig. 7.14 e (B3): with Eq. 7.5 the robot holds a part of the bottle that leaves room for the
  // human hand.
  Fixture f(defaultScene());
  PlanRequest req = f.request(TaskType::kGive, "bottle", "pr2", "human1");
  req.simultaneous_grasp = false;
  const Plan free = planTask(*f.engine, req);
  req.simultaneous_grasp = true;
  const Plan sc = planTask(*f.engine, req);
  ASSERT_TRUE(free.outcome.ok());
  ASSERT_TRUE(sc.outcome.ok());
  // Independent check: some human grasp of the database whose hand boxes hold no point of the
  // robot hand's boxes, sampled every ~5 mm (point-in-box tests, not the planner's 3-D
  // separating-axis test of Eq. 7.5).
  struct Box3 {
    Pose X;  // box frame in the object frame
    Vec3 size;
  };
  const auto boxes = [](const affordance::HandModel& h, const affordance::Grasp& g) {
    std::vector<Box3> out;
    const auto& m = h.modes.at(static_cast<std::size_t>(g.mode));
    for (const affordance::HandBox& b : affordance::handBoxes(h, m, g.opening, g.depth))
      out.push_back({g.X_OG * b.X_GB, b.size});
    return out;
  };
  const auto inside = [](const Box3& b, const Vec3& p) {
    const Vec3 l = b.X.inverse() * p;
    return (l.cwiseAbs() - 0.5 * b.size).maxCoeff() <= 0.0;
  };
  affordance::ObjectDatabase& db = objectDatabase();
  const affordance::HandModel& human_hand = db.hand("human");
  const auto& human = db.get(f.scene.entity(req.object).shape, "human", "bottle").grasps;
  const std::vector<Box3> robot = boxes(db.hand("pr2"), sc.grasp);
  std::vector<Vec3> robot_points;
  for (const Box3& b : robot) {
    const Eigen::Vector3i n = (b.size / 0.005).array().ceil().cast<int>().max(1);
    for (int i = 0; i <= n.x(); ++i)
      for (int j = 0; j <= n.y(); ++j)
        for (int k = 0; k <= n.z(); ++k) {
          const Vec3 u(double(i) / n.x() - 0.5, double(j) / n.y() - 0.5, double(k) / n.z() - 0.5);
          robot_points.push_back(b.X * Vec3(u.cwiseProduct(b.size)));
        }
  }
  bool room = false;
  for (const auto& hg : human) {
    bool clash = false;
    for (const Box3& hb : boxes(human_hand, hg))
      for (const Vec3& p : robot_points) clash |= inside(hb, p);
    if (!clash) room = true;
    if (room) break;
  }
  EXPECT_TRUE(room) << "no human grasp stays clear of the robot's hand";
  // Eq. 7.5 removed the middle grasps from the set (they were in the unconstrained set).
  std::int64_t removed = 0;
  for (const auto& st : sc.stages)
    if (st.name == "grasp_set" && st.rejected.count("no compatible human grasp remains"))
      removed = st.rejected.at("no compatible human grasp remains");
  EXPECT_GT(removed, 0);
  // On this scene the unconstrained plan also ends high on the bottle (its middle grasps fail the
  // pick or the wrist test first), so the d/e contrast of Fig. 7.14 is not asserted here.
  EXPECT_TRUE(free.outcome.ok());
}

TEST(Planner, SameSeedSamePlanBitForBit) {
  Fixture f(defaultScene());
  PlanRequest req = f.request(TaskType::kShow, "bottle", "pr2", "human1");
  req.seed = 42;
  const Plan a = planTask(*f.engine, req), b = planTask(*f.engine, req);
  ASSERT_TRUE(a.outcome.ok());
  nlohmann::json ja = planJson(a, req, f.scene, f.engine->hierarchy()),
                 jb = planJson(b, req, f.scene, f.engine->hierarchy());
  for (auto* j : {&ja, &jb}) {
    j->erase("ms");
    for (auto& s : (*j)["stages"]) s.erase("ms");
  }
  EXPECT_EQ(ja.dump(), jb.dump());
}

TEST(Planner, MakeAccessibleStandsTheLyingToyUprightOnTheTable) {
  Fixture f(bundled("three-objects.yaml"));
  const PlanRequest req = f.request(TaskType::kMakeAccessible, "toy", "pr2", "human1");
  const Plan plan = planTask(*f.engine, req);
  ASSERT_TRUE(plan.outcome.ok()) << plan.outcome.summary();
  EXPECT_NE(plan.facet, plan.initial_facet);  // Figs. 7.16 / 7.20: another resting facet
  EXPECT_LT(std::acos(plan.X_WO.linear().col(2).dot(Vec3::UnitZ())), deg2rad(60) + 1e-9);
  EXPECT_EQ(check::stabilityProblem(f.scene, plan, req.object), "");
  EXPECT_EQ(check::trajectoryCollision(f.scene, req, plan, 0.01), "");
  EXPECT_GE(check::visibleFraction(f.scene, req, plan, false), 0.85);
  EXPECT_TRUE(humanReaches(f, req, plan, f.engine->grid().cell()));
}

TEST(Planner, HideLeavesTheBottleOutOfSightOnASupport) {
  Fixture f(defaultScene());
  const PlanRequest req = f.request(TaskType::kHide, "bottle", "pr2", "human1");
  const Plan plan = planTask(*f.engine, req);
  ASSERT_TRUE(plan.outcome.ok()) << plan.outcome.summary();
  EXPECT_LE(check::visibleFraction(f.scene, req, plan, false), 0.1);
  EXPECT_EQ(check::stabilityProblem(f.scene, plan, req.object), "");
  EXPECT_EQ(check::trajectoryCollision(f.scene, req, plan, 0.01), "");
}

TEST(Planner, ImpossibleTasksNameTheStageThatEmptiedTheSearch) {
  Fixture f(defaultScene());
  // The tape (10 cm across, 3 cm high) is held across its height only, and every such grasp of
  // the gripper hits the table it lies on or the box beside it.
  const Plan wide = planTask(*f.engine, f.request(TaskType::kGive, "tape", "pr2", "human1"));
  ASSERT_FALSE(wide.outcome.ok());
  EXPECT_EQ(wide.outcome.failures.front().stage, "grasp_set");
  EXPECT_NE(wide.outcome.failures.front().message.find("collides with table at the current pose"), std::string::npos)
      << wide.outcome.failures.front().message;
  // human1 cannot reach the bottle now (beyond the maintained levels): nothing is "harder".
  ASSERT_GE(
      static_cast<int>(
          f.engine->leastEffort(*f.scene.findAgent("human1"), *f.scene.findEntity("bottle"), Ability::kReach).effort),
      perspective::kMapLevels);
  const Plan away = planTask(*f.engine, f.request(TaskType::kPutAway, "bottle", "pr2", "human1"));
  ASSERT_FALSE(away.outcome.ok());
  EXPECT_EQ(away.outcome.failures.front().stage, "places");
  EXPECT_NE(away.outcome.failures.front().constraint.find("beyond"), std::string::npos);
}

TEST(Planner, DeadlineFailsAsDeadlineQuickly) {
  Fixture f(defaultScene());
  PlanRequest req = f.request(TaskType::kGive, "bottle", "pr2", "human1");
  req.deadline_ms = 5;
  const Stopwatch w;
  const Plan plan = planTask(*f.engine, req);
  EXPECT_LT(w.elapsedMs(), 500);
  ASSERT_FALSE(plan.outcome.ok());
  EXPECT_EQ(plan.outcome.status, Status::kTimeout);
  EXPECT_EQ(plan.outcome.failures.front().stage, "deadline");
}

TEST(Planner, LeastEffortIsArmTorsoWhenArmAloneCannotWork) {
  // B5 (Fig. 7.18): on the default scene human1 reaches no bottle place at Arm; the plan is found at
  // the next step and capping the human at Arm makes it fail at the candidate places.
  Fixture f(defaultScene());
  PlanRequest req = f.request(TaskType::kGive, "bottle", "pr2", "human1");
  const Plan plan = planTask(*f.engine, req);
  ASSERT_TRUE(plan.outcome.ok());
  EXPECT_EQ(plan.human_effort.reach, Effort::kLimbTorso);
  req.max_human_effort = Effort::kLimb;
  const Plan capped = planTask(*f.engine, req);
  ASSERT_FALSE(capped.outcome.ok());
  EXPECT_NE(capped.outcome.failures.front().stage, "deadline");
  // Independent: a search of the Arm-level step alone (cap) found nothing, while the same place
  // is within human1's Arm_Torso reach states.
  EXPECT_TRUE(humanReaches(f, req, plan, 0.25));
}

TEST(Planner, ThreeSequentialMakeAccessibleRespectEarlierPlacements) {
  // B7 (Fig. 7.17): each plan runs on the world the previous ones left.
  Fixture f(bundled("three-objects.yaml"));
  std::vector<EntityId> placed;
  for (const std::string obj : {"cup", "can", "toy"}) {
    const PlanRequest req = f.request(TaskType::kMakeAccessible, obj, "pr2", "human1");
    const Plan plan = planTask(*f.engine, req);
    ASSERT_TRUE(plan.outcome.ok()) << obj << ": " << plan.outcome.summary();
    EXPECT_EQ(check::trajectoryCollision(f.scene, req, plan, 0.01), "") << obj;
    EXPECT_EQ(check::stabilityProblem(f.scene, plan, req.object), "") << obj;
    applyPlan(f.scene, req, plan);
    placed.push_back(req.object);
    f.refresh();
  }
  world::CollisionWorld cw(f.scene);
  for (std::size_t i = 0; i < placed.size(); ++i)
    for (std::size_t j = i + 1; j < placed.size(); ++j) EXPECT_FALSE(cw.entitiesCollide(placed[i], placed[j]));
}

}  // namespace
}  // namespace manava::manipulation
