#include "manava/manipulation/params.h"

#include "manava/affordance/tasks.h"
#include "manava/core/file_io.h"
#include "manava/core/yaml_input.h"

namespace manava::manipulation {

const char* taskName(TaskType t) {
  switch (t) {
    case TaskType::kShow: return "show";
    case TaskType::kGive: return "give";
    case TaskType::kMakeAccessible: return "make-accessible";
    case TaskType::kHide: return "hide";
    case TaskType::kPutAway: return "put-away";
    case TaskType::kHideAway: return "hide-away";
  }
  return "show";
}

std::optional<TaskType> taskFromName(const std::string& name) {
  for (TaskType t : kAllTasks)
    if (name == taskName(t)) return t;
  return std::nullopt;
}

namespace {

perspective::Effort readEffort(const YamlValue& v, const perspective::EffortHierarchy& h, perspective::Ability a) {
  perspective::Effort e;
  const std::string s = v.asString();
  if (!h.parse(a, s, e)) v.fail(std::string("an effort name of ") + perspective::abilityName(a), "'" + s + "'");
  return e;
}

double readAngle(const YamlValue& v, double lo, double hi) {
  const double d = v.asDouble();
  if (d < lo || d > hi)
    v.fail("an angle in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] deg", v.describe());
  return deg2rad(d);
}

TaskSpec readTask(const YamlValue& v, TaskType t, const perspective::EffortHierarchy& h) {
  using perspective::Ability;
  v.allowOnly({"place", "places", "robot", "grow", "front_tol", "top_tol", "wrist_tol", "simultaneous_grasp",
               "visibility", "weight"});
  TaskSpec s;
  s.type = t;
  s.place = v.at("place").asEnum({"hold", "support"}) == "hold" ? PlaceType::kHold : PlaceType::kSupport;
  s.places = taskName(t);
  if (auto x = v.find("places")) s.places = x->asString();
  const affordance::TaskSpec* lib = affordance::defaultTaskLibrary().find(s.places);
  const YamlValue& where = v.find("places") ? *v.find("places") : v.at("place");
  if (!lib) where.fail("a task of data/affordance/tasks.yaml", "'" + s.places + "'");
  if ((lib->domain == affordance::TaskDomain::kSupport) != (s.place == PlaceType::kSupport))
    where.fail(std::string("an affordance task whose domain is ") + (s.place == PlaceType::kHold ? "free" : "support"),
               "'" + s.places + "'");
  const YamlValue ro = v.at("robot");
  ro.allowOnly({"see", "reach"});
  s.robot_see = readEffort(ro.at("see"), h, Ability::kSee);
  s.robot_reach = readEffort(ro.at("reach"), h, Ability::kReach);
  s.grow = v.at("grow").asNonNegative();
  if (s.grow > 4.0) v.at("grow").fail("a growth factor in [0, 4]", v.at("grow").describe());
  if (auto x = v.find("front_tol")) s.front_tol = readAngle(*x, 0, 180);
  if (auto x = v.find("top_tol")) s.top_tol = readAngle(*x, 0, 180);
  if (auto x = v.find("wrist_tol")) s.wrist_tol = readAngle(*x, 0, 180);
  s.simultaneous_grasp = v.at("simultaneous_grasp").asBool();
  const YamlValue vis = v.at("visibility");
  vis.allowOnly({"min", "max"});
  s.vis_min = vis.at("min").asNonNegative();
  s.vis_max = vis.at("max").asNonNegative();
  if (s.vis_min > s.vis_max || s.vis_max > 1.0) vis.fail("0 <= min <= max <= 1", vis.describe());
  s.weight_near_target = v.at("weight").asEnum({"near_target", "near_object"}) == "near_target";
  return s;
}

}  // namespace

TaskSet loadTaskSet(const std::filesystem::path& file, const perspective::EffortHierarchy& h) {
  using perspective::Ability;
  const YamlValue root = loadYamlFile(file);
  root.allowOnly({"effort_schedule", "tasks"});
  TaskSet ts;
  const YamlValue sched = root.at("effort_schedule");
  if (sched.size() == 0) sched.fail("at least one effort step", "an empty list");
  for (std::size_t i = 0; i < sched.size(); ++i) {
    const YamlValue st = sched[i];
    st.allowOnly({"see", "reach"});
    EffortStep e{readEffort(st.at("see"), h, Ability::kSee), readEffort(st.at("reach"), h, Ability::kReach)};
    if (static_cast<int>(e.see) >= perspective::kMapLevels || static_cast<int>(e.reach) >= perspective::kMapLevels)
      st.fail("levels up to Whole_Body (maps are kept up to level 3)", st.describe());
    ts.schedule.push_back(e);
  }
  const YamlValue tasks = root.at("tasks");
  for (const std::string& k : tasks.keys()) {
    const auto t = taskFromName(k);
    if (!t) tasks.at(k).fail("one of show, give, make-accessible, hide, put-away, hide-away", "'" + k + "'");
    ts.tasks[*t] = readTask(tasks.at(k), *t, h);
  }
  for (TaskType t : kAllTasks)
    if (!ts.tasks.count(t)) tasks.fail(std::string("an entry for task ") + taskName(t), "none");
  return ts;
}

PlannerParams loadPlannerParams(const std::filesystem::path& file) { return params::readYamlFile<PlannerParams>(file); }

const TaskSet& defaultTaskSet() {
  static const TaskSet ts =
      loadTaskSet(dataDir() / "manipulation" / "tasks.yaml", perspective::defaultEffortHierarchy());
  return ts;
}

const PlannerParams& defaultPlannerParams() {
  static const PlannerParams p = loadPlannerParams(dataDir() / "manipulation" / "planner.yaml");
  return p;
}

}  // namespace manava::manipulation
