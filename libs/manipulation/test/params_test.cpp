// Strict readers of data/manipulation/{tasks,planner}.yaml: the bundled files load, bad entries
// fail with file, line and key.
#include "manava/manipulation/params.h"

#include <gtest/gtest.h>

#include <fstream>

#include "manava/core/error.h"
#include "manava/core/file_io.h"
#include "manava/manipulation/object_db.h"

namespace manava::manipulation {
namespace {

std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p;
}

TEST(Params, BundledFilesLoadWithTheSpecThresholds) {
  const TaskSet& ts = defaultTaskSet();
  EXPECT_EQ(ts.schedule.size(), 3u);
  EXPECT_DOUBLE_EQ(ts.at(TaskType::kGive).vis_min, 0.9);
  EXPECT_DOUBLE_EQ(ts.at(TaskType::kHide).vis_max, 0.05);
  EXPECT_TRUE(ts.at(TaskType::kGive).simultaneous_grasp);
  EXPECT_NEAR(*ts.at(TaskType::kShow).wrist_tol, deg2rad(75), 1e-12);
  EXPECT_EQ(ts.at(TaskType::kPutAway).human_reach, AbilityRule::kHarder);
  const PlannerParams& p = defaultPlannerParams();
  EXPECT_TRUE(p.robot_hands.count("pr2"));
  EXPECT_TRUE(p.robot_hands.count("jido"));
  EXPECT_DOUBLE_EQ(p.lift, 0.15);
}

TEST(Params, UnknownKeyAndBadRangeNameTheKey) {
  std::string text = readTextFile(dataDir() / "manipulation" / "tasks.yaml");
  const std::string bad = text + "\n";
  std::string typo = text;
  typo.replace(typo.find("wrist_tol: 75"), 13, "wrist_tl: 75");
  try {
    loadTaskSet(writeTemp("tasks_typo.yaml", typo), perspective::defaultEffortHierarchy());
    FAIL() << "accepted an unknown key";
  } catch (const InputError& e) {
    EXPECT_NE(e.formatAll().find("wrist_tl"), std::string::npos) << e.formatAll();
    EXPECT_NE(e.formatAll().find("tasks_typo.yaml:"), std::string::npos);
  }
  std::string range = text;
  range.replace(range.find("visibility: {min: 0.9, max: 1.0}"), 32, "visibility: {min: 0.9, max: 0.5}");
  EXPECT_THROW(loadTaskSet(writeTemp("tasks_range.yaml", range), perspective::defaultEffortHierarchy()), InputError);
  std::string effort = text;
  effort.replace(effort.find("hidden_at: Head"), 15, "hidden_at: Neck");
  EXPECT_THROW(loadTaskSet(writeTemp("tasks_effort.yaml", effort), perspective::defaultEffortHierarchy()), InputError);
}

TEST(ObjectDb, StablePlacementsOfABoxAndACylinder) {
  // A box has six stable faces; the 6 x 16 cm faces are the most stable (3 cm from COM to edge).
  const auto box = stablePlacements(world::Box{Vec3(0.06, 0.05, 0.16)}, 11);
  ASSERT_EQ(box.size(), 6u);
  EXPECT_NEAR(box.front().stability, 0.03, 1e-6);
  EXPECT_NEAR(std::abs(box.front().normal_O.y()), 1.0, 1e-9);
  EXPECT_NEAR(box.back().stability, 0.025, 1e-6);
  // A 16-sided cylinder: two caps and 16 side facets, the caps first (radius 3.5 cm > half a side).
  const auto cyl = stablePlacements(world::Cylinder{0.035, 0.25}, 40);
  EXPECT_EQ(cyl.size(), 18u);
  EXPECT_NEAR(std::abs(cyl.front().normal_O.z()), 1.0, 1e-9);
}

TEST(ObjectDb, SimultaneousGraspsExcludeTheRobotsBand) {
  // A centre grasp of the bottle by the PR2 hand leaves no compatible human grasp; a high one does.
  const PlannerParams& p = defaultPlannerParams();
  const world::Shape bottle = world::Cylinder{0.035, 0.25};
  const auto robot = sampleGrasps(bottle, p.robot_hands.at("pr2"), 80);
  const auto human = sampleGrasps(bottle, p.human_hand, 80);
  int centre = -1, high = -1;
  for (const Grasp& g : robot) {
    const double z = g.X_OG.translation().z();
    if (g.X_OG.linear().col(2).z() != 0.0) continue;  // side grasps only
    if (std::abs(z) < 1e-9 && centre < 0) centre = g.id;
    if (z > 0.08 && high < 0) high = g.id;
  }
  ASSERT_GE(centre, 0);
  ASSERT_GE(high, 0);
  EXPECT_TRUE(
      compatibleHumanGrasps(robot[static_cast<std::size_t>(centre)], p.robot_hands.at("pr2"), human, p.human_hand)
          .empty());
  EXPECT_FALSE(
      compatibleHumanGrasps(robot[static_cast<std::size_t>(high)], p.robot_hands.at("pr2"), human, p.human_hand)
          .empty());
}

}  // namespace
}  // namespace manava::manipulation
