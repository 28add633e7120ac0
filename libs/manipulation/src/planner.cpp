// Set-up, validation and result assembly of the ch. 7 planner; the stages are in stages.cpp.
#include <fmt/format.h>

#include <algorithm>

#include "manava/affordance/agent_affordances.h"
#include "manava/core/file_io.h"
#include "planner_internal.h"

namespace manava::manipulation {

std::uint64_t mixSeed(std::uint64_t seed, std::initializer_list<std::uint64_t> key) {
  auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  std::uint64_t h = mix(seed);
  for (std::uint64_t k : key) h = mix(h ^ k);
  return h;
}

namespace {

/// The entity the object rests on: highest top within 3 cm below the object's bottom, overlapping
/// its footprint (the original code lowers the object 3 cm and looks for a contact).
EntityId supportUnder(const world::Scene& s, EntityId object) {
  const Aabb ob = s.entityAabb(object);
  EntityId best;
  double best_top = -1e9;
  for (std::size_t i = 0; i < s.entities().size(); ++i) {
    const EntityId e(static_cast<EntityId::value_type>(i));
    if (e == object || s.entity(e).kind == world::EntityKind::Agent) continue;
    const Aabb b = s.entityAabb(e);
    const bool xy =
        b.min.x() <= ob.max.x() && ob.min.x() <= b.max.x() && b.min.y() <= ob.max.y() && ob.min.y() <= b.max.y();
    if (xy && b.max.z() <= ob.min.z() + 0.01 && b.max.z() >= ob.min.z() - 0.03 && b.max.z() > best_top) {
      best_top = b.max.z();
      best = e;
    }
  }
  return best;
}

/// The affordance evaluation the planner asks for: cooperative maps grown by `grow` x l; for
/// competitive tasks the column above a support cell that must stay unseen / unreached is the
/// object's smallest side high (the lowest it can rest: the planner tries every stable placement,
/// and the ray-cast visibility stays the final test), not its longest side.
affordance::TaskParams placeParams(double grow, const world::Scene& scene, EntityId object) {
  affordance::TaskParams tp = affordance::loadTaskParams(dataDir() / "affordance" / "tasks.yaml");
  const Vec3 size = shapeAabb(scene.entity(object).shape, Pose::Identity()).size();
  tp.grow_factor = grow;
  tp.shrink_factor = size.maxCoeff() > 0 ? size.minCoeff() / size.maxCoeff() : 0.0;
  tp.max_candidates = 0;
  return tp;
}

Plan invalid(const PlanRequest& req, const std::string& msg) {
  Plan p;
  p.task = req.task;
  p.outcome.status = Status::kInvalidInput;
  FailureRecord f;
  f.stage = "request";
  f.message = msg;
  p.outcome.failures.push_back(f);
  return p;
}

}  // namespace

PlannerContext::PlannerContext(const perspective::PerspectiveEngine& e, const PlanRequest& r, const TaskSpec& t,
                               const TaskSet& ts, const PlannerParams& p, affordance::TaskEvaluator* shared)
    : engine(e),
      scene(e.scene()),
      req(r),
      task(t),
      tasks(ts),
      params(p),
      deadline(Deadline::in(r.deadline_ms / 1000.0)),
      work(e.scene(), r.performer, r.object) {
  robot = &scene.agent(req.performer);
  human = &scene.agent(req.target);
  if (req.simultaneous_grasp) task.simultaneous_grasp = *req.simultaneous_grasp;
  const world::Entity& obj = scene.entity(req.object);
  props =
      objectProps(obj.shape, affordance::handNameOf(*robot), task.simultaneous_grasp, obj.props.weight_kg, obj.name);
  samples = sampleSurface(obj.shape, params.visibility.samples);
  X_WO0 = obj.X_WE;
  object_now = X_WO0;
  initial_support = supportUnder(scene, req.object);
  const auto& hs = human->model->semantics;
  eye = (human->X_WL[static_cast<std::size_t>(hs.eye_link)] * hs.X_LE).translation();
  // The library's growth radius is grow_factor x l; the planner's task table sets the factor.
  const affordance::TaskLibrary& library = shared ? shared->library() : affordance::defaultTaskLibrary();
  place_task = library.find(task.places);
  const affordance::TaskParams tp = placeParams(task.grow, scene, req.object);
  // (the growth factor matters to cooperative tasks only, the column height to competitive ones)
  const bool same = shared && place_task &&
                    (place_task->cooperative ? shared->params().grow_factor == tp.grow_factor
                                             : shared->params().shrink_factor == tp.shrink_factor);
  if (same) {
    evaluator = shared;
  } else {
    own_evaluator = std::make_unique<affordance::TaskEvaluator>(e, library, tp);
    evaluator = own_evaluator.get();
  }
  caps = engine.agent(req.target).caps;
  if (req.max_human_effort) {
    caps.see = std::min(caps.see, *req.max_human_effort);
    caps.reach = std::min(caps.reach, *req.max_human_effort);
  }
  const world::KinematicModel& km = robot->model->kinematics;
  X_WL0 = robot->X_WL;
  X_WR = robot->X_WL.front();
  for (std::size_t a = 0; a < robot->model->semantics.arms.size(); ++a) {
    const world::Arm& arm = robot->model->semantics.arms[a];
    arms.emplace_back(*robot->model, static_cast<int>(a), robot->q);
    arm_links.push_back(km.subtree(arm.shoulder_link));
    hand_links.push_back(km.subtree(km.joints[arm.joints.back()].child_link));
    reach_length.push_back(arm.reach_length);
  }
  grasp_lists.resize(arms.size());
}

Eigen::VectorXd PlannerContext::fullConfig(int arm, const Eigen::VectorXd& qa) const {
  Eigen::VectorXd q = robot->q;
  arms[static_cast<std::size_t>(arm)].setArm(q, qa);
  return q;
}

std::vector<Pose> PlannerContext::linkPoses(const Eigen::VectorXd& q) const {
  std::vector<Pose> X;
  world::forwardKinematics(robot->model->kinematics, robot->X_WB, q, X);
  return X;
}

void PlannerContext::putObject(const Pose& X_WO) {
  if (X_WO.matrix() == object_now.matrix()) return;
  work.placeObject(X_WO);
  object_now = X_WO;
}

std::string PlannerContext::configInvalid(int arm, const Eigen::VectorXd& qa, const ObjectMode& mode) {
  const std::vector<Pose> X = linkPoses(fullConfig(arm, qa));
  std::vector<EntityId> ignore;
  if (mode.kind == ObjectMode::kObstacle)
    putObject(mode.X);
  else
    ignore.push_back(req.object);
  const std::string hit = work.robotContact(X, arm_links[static_cast<std::size_t>(arm)], ignore, true);
  if (!hit.empty()) return "arm collides with " + hit;
  if (mode.kind == ObjectMode::kAttached) {
    const int tool = robot->model->semantics.arms[static_cast<std::size_t>(arm)].hand_link;
    putObject(X[static_cast<std::size_t>(tool)] * mode.X);
    const std::string oh = work.objectContact(mode.ignore);
    if (!oh.empty()) return "held object collides with " + oh;
  }
  return {};
}

StateValidity PlannerContext::validity(int arm, const ObjectMode& mode) {
  return [this, arm, mode](const Eigen::VectorXd& qa) { return configInvalid(arm, qa, mode).empty(); };
}

std::optional<Eigen::VectorXd> PlannerContext::ik(int arm, const Pose& X_WT, const Eigen::VectorXd& seed,
                                                  std::uint64_t key, const ObjectMode& mode, const std::string& what,
                                                  std::string& why) {
  Rng rng(mixSeed(req.seed, {key}));
  const IkParams& ip = params.ik;
  std::string last;
  auto accept = [&](const Eigen::VectorXd& qa) {
    last = configInvalid(arm, qa, mode);
    return last.empty();
  };
  int rejected = 0;
  auto q = arms[static_cast<std::size_t>(arm)].solve(X_WR.inverse() * X_WT, seed, rng, ip, deadline, accept, &rejected);
  if (!q) why = rejected > 0 ? what + ": " + last : "no IK for " + what;
  return q;
}

TrajectorySegment PlannerContext::segment(const std::string& name, bool holding, const JointPath& path) const {
  TrajectorySegment s;
  s.name = name;
  s.holding = holding;
  s.q = densify(path, params.motion.output_step);
  double t = 0;
  for (std::size_t i = 0; i < s.q.size(); ++i) {
    if (i > 0) t += (s.q[i] - s.q[i - 1]).cwiseAbs().maxCoeff() / params.motion.joint_speed;
    s.t.push_back(t);
  }
  return s;
}

affordance::TaskEvaluator placeEvaluator(const perspective::PerspectiveEngine& engine, EntityId object,
                                         const TaskSet& tasks) {
  return affordance::TaskEvaluator(engine, affordance::defaultTaskLibrary(),
                                   placeParams(tasks.at(TaskType::kGive).grow, engine.scene(), object));
}

Plan planTask(const perspective::PerspectiveEngine& engine, const PlanRequest& req, const TaskSet& tasks,
              const PlannerParams& params, affordance::TaskEvaluator* places) {
  const Stopwatch watch;
  const world::Scene& scene = engine.scene();
  if (!req.object.valid() || req.object.value() >= scene.entities().size() ||
      scene.entity(req.object).kind != world::EntityKind::Object)
    return invalid(req, "the object must be an entity of kind object");
  if (!req.performer.valid() || req.performer.value() >= scene.agents().size() || scene.agent(req.performer).isHuman())
    return invalid(req, "the performer must be a robot of the scene");
  const world::Agent& robot = scene.agent(req.performer);
  if (robot.model->semantics.arms.empty()) return invalid(req, "robot '" + robot.name + "' has no arms");
  const std::string hand = affordance::handNameOf(robot);
  if (hand.empty() || hand == "human")
    return invalid(req, "robot model '" + robot.model->name +
                            "' has no gripper model in the affordance layer (gripper_geometry in data/robots)");
  if (!req.target.valid() || req.target.value() >= scene.agents().size() || !scene.agent(req.target).isHuman())
    return invalid(req, "the target must be a human of the scene");
  if (!(req.deadline_ms > 0)) return invalid(req, "the deadline must be > 0 ms");

  PlannerContext ctx(engine, req, tasks.at(req.task), tasks, params, places);
  if (!ctx.place_task) return invalid(req, "the affordance library has no task '" + ctx.task.places + "'");
  Pipeline<Candidate> pipe;
  buildStages(ctx, pipe);
  SearchResult<Candidate> r = pipe.run(Candidate{}, ctx.deadline);

  Plan plan;
  plan.task = req.task;
  plan.outcome = r.outcome;
  plan.stages = r.stages;
  plan.ik_solver = ikSolverName(effectiveSolver(params.ik.solver));
  plan.initial_facet = restingFacet(ctx.props.placements, ctx.X_WO0.linear());
  if (!r.solution) {
    if (r.deepest) {
      plan.partial_stage = r.stages[static_cast<std::size_t>(r.deepest_stage)].name;
      if (r.deepest->step >= 0 && r.deepest_stage >= 1) plan.partial_place = r.deepest->p;
    }
    plan.ms = watch.elapsedMs();
    return plan;
  }
  const Candidate& c = *r.solution;
  const ArmKinematics& arm = ctx.arms[static_cast<std::size_t>(c.arm)];
  const PickResult& pick = ctx.picks.at({c.arm, c.grasp});
  plan.effort_step = c.step;
  plan.human_effort = tasks.schedule[static_cast<std::size_t>(c.step)];
  plan.arm = c.arm;
  plan.arm_side = robot.model->semantics.arms[static_cast<std::size_t>(c.arm)].side;
  for (int qi : arm.qIndex()) {
    plan.joint_q_index.push_back(qi);
    for (const world::Joint& j : robot.model->kinematics.joints)
      if (j.q_index == qi) plan.joint_names.push_back(j.name);
  }
  plan.grasp = ctx.props.robot_grasps[static_cast<std::size_t>(c.grasp)];
  plan.grasp_id = c.grasp;
  plan.X_WO = c.X_WO;
  plan.support = c.support;
  plan.facet = c.facet;
  plan.q_grasp = ctx.fullConfig(c.arm, pick.qa_grasp);
  plan.q_place = ctx.fullConfig(c.arm, c.qa_place);
  plan.trajectories.push_back(ctx.segment("reach", false, pick.reach));
  plan.trajectories.push_back(ctx.segment("grasp", false, pick.approach));
  plan.trajectories.push_back(ctx.segment("lift", true, pick.lift));
  for (const TrajectorySegment& s : c.carry) plan.trajectories.push_back(s);
  plan.visibility = c.visibility;
  plan.ms = watch.elapsedMs();
  return plan;
}

void applyPlan(world::Scene& scene, const PlanRequest& req, const Plan& plan) {
  if (plan.outcome.ok()) scene.setEntityPose(req.object, plan.X_WO);
}

}  // namespace manava::manipulation
