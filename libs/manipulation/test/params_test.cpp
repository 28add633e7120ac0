// Strict readers of data/manipulation/{tasks,planner}.yaml: the bundled files load, bad entries
// fail with file, line and key.
#include "manava/manipulation/params.h"

#include <gtest/gtest.h>

#include <fstream>

#include "manava/core/error.h"
#include "manava/core/file_io.h"
#include "manava/manipulation/object_props.h"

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
  EXPECT_EQ(ts.at(TaskType::kPutAway).places, "put-away");
  EXPECT_EQ(ts.at(TaskType::kHide).places, "hide-behind");
  const PlannerParams& p = defaultPlannerParams();
  EXPECT_DOUBLE_EQ(p.motion.lift, 0.15);
  EXPECT_NEAR(p.search.orientation_step, deg2rad(40), 1e-12);
  EXPECT_EQ(p.ik.solver, IkSolverKind::kLma);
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
  effort.replace(effort.find("robot: {see: Head"), 17, "robot: {see: Neck");
  EXPECT_THROW(loadTaskSet(writeTemp("tasks_effort.yaml", effort), perspective::defaultEffortHierarchy()), InputError);
  // An affordance task that does not exist, or whose domain is not the task's place, names the key.
  std::string places = text;
  places.replace(places.find("places: hide-behind"), 19, "places: hide-under");
  try {
    loadTaskSet(writeTemp("tasks_places.yaml", places), perspective::defaultEffortHierarchy());
    FAIL() << "accepted an unknown affordance task";
  } catch (const InputError& e) {
    EXPECT_NE(e.formatAll().find("hide-under"), std::string::npos) << e.formatAll();
  }
  places = text;
  places.replace(places.find("places: hide-behind"), 19, "places: give       ");
  EXPECT_THROW(loadTaskSet(writeTemp("tasks_domain.yaml", places), perspective::defaultEffortHierarchy()), InputError);
}

TEST(Params, PlannerParamsThroughTheCoreFacility) {
  // Unknown key and out-of-range value name the file, line and key.
  const auto bad = writeTemp("planner_bad.yaml", "search:\n  max_places: 0\nik:\n  solvr: lma\n");
  try {
    loadPlannerParams(bad);
    FAIL() << "accepted an unknown key";
  } catch (const InputError& e) {
    EXPECT_NE(e.formatAll().find("solvr"), std::string::npos) << e.formatAll();
  }
  const auto range = writeTemp("planner_range.yaml", "search:\n  max_places: 0\n");
  try {
    loadPlannerParams(range);
    FAIL() << "accepted max_places 0";
  } catch (const InputError& e) {
    EXPECT_NE(e.formatAll().find("planner_range.yaml:2"), std::string::npos) << e.formatAll();
    EXPECT_NE(e.formatAll().find("max_places"), std::string::npos) << e.formatAll();
  }
  // A partial file overrides only its keys; the JSON echo read back as YAML is the same.
  const PlannerParams p = loadPlannerParams(writeTemp("planner_part.yaml", "ik: {solver: nr-jl, restarts: 3}\n"));
  EXPECT_EQ(p.ik.solver, IkSolverKind::kNrJl);
  EXPECT_EQ(p.ik.restarts, 3);
  EXPECT_EQ(p.motion.lift, PlannerParams{}.motion.lift);
  const nlohmann::json echo = params::toJson(p);
  EXPECT_EQ(echo["ik"]["solver"], "nr-jl");
  EXPECT_NEAR(echo["search"]["orientation_step"].get<double>(), 40.0, 1e-9);
  const PlannerParams back = loadPlannerParams(writeTemp("planner_echo.yaml", echo.dump()));
  EXPECT_EQ(params::toJson(back), echo);
  EXPECT_TRUE(params::validate(back).empty());
}

TEST(ObjectProps, ComeFromTheAffordanceDatabase) {
  // The planner keeps no grasp or placement code: its view is the affordance layer's database.
  const world::Shape bottle = world::Cylinder{0.035, 0.25};
  const ObjectProps p = objectProps(bottle, "pr2", true, 0.0, "params-test-bottle");
  affordance::ObjectDatabase fresh(std::filesystem::temp_directory_path() / "manava-objprops-test", dataDir(),
                                   affordance::loadGraspParams(dataDir() / "affordance" / "grasps.yaml"));
  const affordance::ObjectProperties& r = fresh.get(bottle, "pr2");
  ASSERT_FALSE(p.robot_grasps.empty());
  ASSERT_EQ(p.robot_grasps.size(), r.grasps.size());
  EXPECT_TRUE(p.robot_grasps.front().X_OG.isApprox(r.grasps.front().X_OG, 1e-9));
  EXPECT_EQ(p.placements.size(), r.placements.size());
  EXPECT_EQ(p.yaws, r.yaws);
  ASSERT_EQ(p.X_OT.size(), p.robot_grasps.size());
  ASSERT_EQ(p.compatible.size(), p.robot_grasps.size());
  // Eq. 7.5 discriminates on the bottle: some robot grasps leave the human a grasp, some do not.
  std::size_t none = 0;
  for (const auto& c : p.compatible) none += c.empty() ? 1 : 0;
  EXPECT_GT(none, 0u);
  EXPECT_LT(none, p.compatible.size());
  // The resting facet of the upright bottle is its bottom cap.
  const int f = restingFacet(p.placements, Mat3::Identity());
  ASSERT_GE(f, 0);
  EXPECT_NEAR(p.placements[static_cast<std::size_t>(f)].normal_O.z(), -1.0, 1e-6);
}

}  // namespace
}  // namespace manava::manipulation
