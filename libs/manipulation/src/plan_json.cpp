#include "manava/manipulation/plan_json.h"

#include <fmt/format.h>

namespace manava::manipulation {

using nlohmann::json;

json planJson(const Plan& plan, const PlanRequest& req, const world::Scene& scene,
              const perspective::EffortHierarchy& h) {
  using perspective::Ability;
  json j;
  j["status"] = plan.outcome.ok() ? "ok" : "failed";
  j["outcome"] = std::string(toString(plan.outcome.status));
  j["task"] = taskName(plan.task);
  j["object"] = req.object.valid() && req.object.value() < scene.entities().size() ? scene.entity(req.object).name : "";
  j["performer"] =
      req.performer.valid() && req.performer.value() < scene.agents().size() ? scene.agent(req.performer).name : "";
  j["target"] = req.target.valid() && req.target.value() < scene.agents().size() ? scene.agent(req.target).name : "";
  j["seed"] = req.seed;
  j["ms"] = plan.ms;
  j["ik_solver"] = plan.ik_solver;
  json stages = json::array();
  for (const StageStats& s : plan.stages) {
    json st{{"name", s.name}, {"kind", stageKindName(s.kind)}, {"in", s.in}, {"out", s.out}, {"ms", s.ms}};
    st["rejected"] = s.rejected;
    stages.push_back(st);
  }
  j["stages"] = stages;
  if (!plan.outcome.ok()) {
    const FailureRecord* f = plan.outcome.failures.empty() ? nullptr : &plan.outcome.failures.front();
    j["failure"] = {{"stage", f ? f->stage : "unknown"}, {"reason", f ? f->message : "no candidate"}};
    if (f && !f->constraint.empty()) j["failure"]["constraint"] = f->constraint;
    if (f) j["failure"]["counts"] = f->counts;
    if (!plan.partial_stage.empty()) {
      j["partial"] = {{"stage", plan.partial_stage}};
      if (plan.partial_place)
        j["partial"]["place"] = {plan.partial_place->x(), plan.partial_place->y(), plan.partial_place->z()};
    }
    for (const char* k :
         {"human_effort", "arm", "grasp", "place", "support", "robot_configs", "trajectories", "visibility"})
      j[k] = nullptr;
    j["trajectories"] = json::array();
    return j;
  }
  j["human_effort"] = {{"see", h.name(Ability::kSee, plan.human_effort.see)},
                       {"reach", h.name(Ability::kReach, plan.human_effort.reach)},
                       {"step", plan.effort_step}};
  j["arm"] = plan.arm_side;
  const Vec3 gp = plan.grasp.X_OG.translation(), gr = rpyFromRotation(plan.grasp.X_OG.linear());
  j["grasp"] = {{"id", plan.grasp_id},
                {"xyz", {gp.x(), gp.y(), gp.z()}},
                {"rpy", {rad2deg(gr.x()), rad2deg(gr.y()), rad2deg(gr.z())}},
                {"quality", plan.grasp.quality}};
  const Vec3 p = plan.X_WO.translation(), r = rpyFromRotation(plan.X_WO.linear());
  j["place"] = {{"xyz", {p.x(), p.y(), p.z()}}, {"rpy", {rad2deg(r.x()), rad2deg(r.y()), rad2deg(r.z())}}};
  if (plan.facet >= 0) j["place"]["facet"] = plan.facet;
  j["initial_facet"] = plan.initial_facet;
  j["support"] = plan.support.valid() ? json(scene.entity(plan.support).name) : json(nullptr);
  json cg, cp;
  for (std::size_t i = 0; i < plan.joint_names.size(); ++i) {
    cg[plan.joint_names[i]] = plan.q_grasp[plan.joint_q_index[i]];
    cp[plan.joint_names[i]] = plan.q_place[plan.joint_q_index[i]];
  }
  j["robot_configs"] = {{"grasp", cg}, {"place", cp}};
  json tr = json::array();
  for (const TrajectorySegment& s : plan.trajectories) {
    json w = json::array();
    for (std::size_t i = 0; i < s.q.size(); ++i) {
      json q = json::array();
      for (int k = 0; k < s.q[i].size(); ++k) q.push_back(s.q[i][k]);
      w.push_back({{"t", s.t[i]}, {"q", q}});
    }
    tr.push_back({{"name", s.name}, {"holding", s.holding}, {"joints", plan.joint_names}, {"waypoints", w}});
  }
  j["trajectories"] = tr;
  j["visibility"] = plan.visibility;
  return j;
}

std::string planSummary(const Plan& plan, const PlanRequest& req, const world::Scene& scene,
                        const perspective::EffortHierarchy& h) {
  using perspective::Ability;
  const std::string head = fmt::format("{} {} by {} for {}", taskName(plan.task), scene.entity(req.object).name,
                                       scene.agent(req.performer).name, scene.agent(req.target).name);
  if (!plan.outcome.ok())
    return fmt::format("{}: failed in {:.0f} ms: {}", head, plan.ms,
                       plan.outcome.failures.empty() ? "no candidate" : plan.outcome.failures.front().format());
  const Vec3 p = plan.X_WO.translation();
  return fmt::format(
      "{}: ok in {:.0f} ms; human effort see {} / reach {}; {} arm, grasp {}; place ({:.2f}, {:.2f}, {:.2f}){}; "
      "visible {:.2f}",
      head, plan.ms, h.name(Ability::kSee, plan.human_effort.see), h.name(Ability::kReach, plan.human_effort.reach),
      plan.arm_side, plan.grasp_id, p.x(), p.y(), p.z(),
      plan.support.valid() ? " on " + scene.entity(plan.support).name : std::string(), plan.visibility);
}

}  // namespace manava::manipulation
