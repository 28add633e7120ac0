// The perspective engine: orchestrates states, per-state results, cumulative Mightability Maps,
// least feasible efforts (thesis §4.5, §4.7) and incremental updates (§4.5.2).
#include <algorithm>

#include "engine_internal.h"
#include "manava/core/deadline.h"
#include "manava/world/kinematics.h"

namespace manava::perspective {

const char* seeStatusName(SeeStatus s) {
  switch (s) {
    case SeeStatus::kVisible: return "visible";
    case SeeStatus::kOccluded: return "occluded";
    case SeeStatus::kInvisible: return "invisible";
  }
  return "?";
}
const char* reachStatusName(ReachStatus s) {
  switch (s) {
    case ReachStatus::kReachable: return "reachable";
    case ReachStatus::kObstructed: return "obstructed";
    case ReachStatus::kUnreachable: return "unreachable";
  }
  return "?";
}


PerspectiveEngine::PerspectiveEngine(const world::Scene& scene, const PerspectiveParams& params,
                                     const EffortHierarchy& hierarchy)
    : scene_(scene), params_(params), hierarchy_(hierarchy) {
  const auto problems = params_.validate();
  if (!problems.empty()) {
    std::vector<InputIssue> issues;
    for (const auto& p : problems) issues.push_back({{}, "perspective params", p, "invalid value"});
    throw InputError(std::move(issues));
  }
  Stopwatch sw;
  grid_ = std::make_unique<WorkspaceGrid>(scene, params_.grid);
  timing_.grid_ms = sw.elapsedMs();
  impl_ = std::make_unique<Impl>(scene);
  agents_.resize(scene.agents().size());
  impl_->stencils.resize(scene.agents().size());
  for (std::size_t i = 0; i < scene.agents().size(); ++i) {
    const world::Agent& a = scene.agents()[i];
    agents_[i].agent = AgentId(static_cast<std::uint32_t>(i));
    agents_[i].caps = parseEffortCaps(hierarchy_, a.name, a.max_effort.see, a.max_effort.reach, a.max_effort.where);
  }
}

PerspectiveEngine::~PerspectiveEngine() = default;

std::vector<EntityId> PerspectiveEngine::objects() const {
  std::vector<EntityId> out;
  for (std::size_t e = 0; e < scene_.entities().size(); ++e)
    if (scene_.entities()[e].kind == world::EntityKind::Object) out.push_back(EntityId(static_cast<std::uint32_t>(e)));
  return out;
}

namespace {

void buildStencils(const world::Scene& scene, AgentId id, const PerspectiveParams& params, double cell,
                   std::vector<detail::ReachStencil>& out) {
  const world::Agent& a = scene.agent(id);
  const double yaw = detail::baseYaw(a.X_WB);
  const ReachWindow w = detail::windowFor(params, a);
  out.clear();
  for (const world::Arm& arm : a.model->semantics.arms)
    out.push_back(detail::buildStencil(arm.reach_length * params.reach_scale, cell, yaw, w, arm.side != "left"));
}

/// Recomputes maps and least efforts of one agent from its per-state results.
void finishAgent(const world::Scene& scene, const WorkspaceGrid& grid, const PerspectiveParams& params,
                 AgentPerspective& ap) {
  const std::size_t n = grid.cellCount(), ne = scene.entities().size();
  const world::Agent& agent = scene.agent(ap.agent);
  const std::size_t arms = agent.model->semantics.arms.size();
  for (int L = 0; L < kMapLevels; ++L) {
    ap.see_maps[static_cast<std::size_t>(L)] = Bitset(n);
    ap.reach_maps[static_cast<std::size_t>(L)].assign(arms, Bitset(n));
  }
  for (std::size_t k = 0; k < ap.see_states.size(); ++k) {
    const int L = static_cast<int>(ap.states[static_cast<std::size_t>(ap.see_states[k])].spec->level);
    for (int M = L; M < kMapLevels; ++M) ap.see_maps[static_cast<std::size_t>(M)] |= ap.see[k].visible;
  }
  for (std::size_t k = 0; k < ap.reach_states.size(); ++k) {
    const int L = static_cast<int>(ap.states[static_cast<std::size_t>(ap.reach_states[k])].spec->level);
    for (int M = L; M < kMapLevels; ++M)
      for (std::size_t h = 0; h < arms; ++h) ap.reach_maps[static_cast<std::size_t>(M)][h] |= ap.reach[k].reachable[h];
  }
  // Least efforts. States are in catalogue order, which is ordered by level.
  ap.least.assign(ne, {});
  std::vector<Pose> X_WL;
  world::forwardKinematics(agent.model->kinematics, agent.X_WB, agent.q, X_WL);
  for (std::size_t e = 0; e < ne; ++e) {
    const EntityId eid(static_cast<std::uint32_t>(e));
    if (eid == agent.entity) continue;
    // See.
    LeastEffort& ls = ap.least[e][0];
    for (std::size_t k = 0; k < ap.see_states.size(); ++k) {
      const VirtualState& vs = ap.states[static_cast<std::size_t>(ap.see_states[k])];
      const ObjectSee& os = ap.see[k].objects[e];
      if (os.status == SeeStatus::kVisible && ls.state.empty()) {
        ls.effort = vs.spec->level;
        ls.actions = vs.spec->actions;
        ls.state = vs.spec->code;
        ls.score = os.score;
        break;
      }
      if (os.status == SeeStatus::kOccluded && ls.blockers.empty()) ls.blockers = os.occluders;
    }
    // Reach: in hand first (No_Effort), then the states.
    LeastEffort& lr = ap.least[e][1];
    const Aabb box = scene.entityAabb(eid);
    for (std::size_t h = 0; h < arms && lr.state.empty(); ++h) {
      const Vec3 p = X_WL[static_cast<std::size_t>(agent.model->semantics.arms[h].hand_link)].translation();
      const Vec3 q = p.cwiseMax(box.min).cwiseMin(box.max);
      if (scene.entity(eid).kind == world::EntityKind::Object && (p - q).norm() <= params.in_hand_distance) {
        lr.effort = Effort::kNone;
        lr.state = "in_hand";
        lr.hand = static_cast<int>(h);
      }
    }
    for (std::size_t k = 0; k < ap.reach_states.size() && lr.state.empty(); ++k) {
      const VirtualState& vs = ap.states[static_cast<std::size_t>(ap.reach_states[k])];
      int best = -1, best_cells = 0;
      for (std::size_t h = 0; h < arms; ++h) {
        const ObjectReach& orr = ap.reach[k].objects[h][e];
        if (orr.status == ReachStatus::kReachable && orr.reachable_cells > best_cells) {
          best = static_cast<int>(h);
          best_cells = orr.reachable_cells;
        }
        if (orr.status == ReachStatus::kObstructed && lr.blockers.empty()) lr.blockers = orr.obstructors;
      }
      if (best >= 0) {
        lr.effort = vs.spec->level;
        lr.actions = vs.spec->actions;
        lr.state = vs.spec->code;
        lr.hand = best;
      }
    }
  }
}

/// States sharing a fan with any state in `redo` are recomputed with it, so the fan (and thus the
/// result) is the one a full computation builds.
std::vector<int> expandToGroups(const AgentPerspective& ap, const std::vector<int>& redo, const PerspectiveParams& params) {
  if (redo.empty()) return redo;
  std::vector<int> out;
  for (const auto& g : detail::groupByEye(ap.states, ap.see_states, params.eye_share_distance)) {
    bool any = false;
    for (int s : g) any = any || std::find(redo.begin(), redo.end(), s) != redo.end();
    if (any) out.insert(out.end(), g.begin(), g.end());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

void PerspectiveEngine::computeAll(const ComputeRequest& req) {
  Stopwatch total;
  double states_ms = 0;
  impl_->entity_boxes.clear();
  for (std::size_t e = 0; e < scene_.entities().size(); ++e)
    impl_->entity_boxes.push_back(scene_.entityAabb(EntityId(static_cast<std::uint32_t>(e))));
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    AgentPerspective& ap = agents_[i];
    const AgentId id = ap.agent;
    Stopwatch st;
    ap.states = detail::enumerateStates(scene_, id, impl_->collision, params_, hierarchy_, ap.caps);
    buildStencils(scene_, id, params_, grid_->cell(), impl_->stencils[i]);
    states_ms += st.elapsedMs();
    ap.see_states.clear();
    ap.reach_states.clear();
    for (std::size_t s = 0; s < ap.states.size(); ++s)
      (ap.states[s].spec->ability == Ability::kSee ? ap.see_states : ap.reach_states).push_back(static_cast<int>(s));
    // See: results indexed by position in see_states.
    std::vector<SeeResult> see(ap.states.size());
    detail::computeSee(*grid_, scene_, id, ap.states, ap.see_states, params_, req.naive, see, impl_->see_scratch);
    ap.see.clear();
    for (int s : ap.see_states) ap.see.push_back(std::move(see[static_cast<std::size_t>(s)]));
    ap.reach.assign(ap.reach_states.size(), {});
    for (std::size_t k = 0; k < ap.reach_states.size(); ++k)
      detail::computeReach(*grid_, scene_, id, ap.states[static_cast<std::size_t>(ap.reach_states[k])], impl_->stencils[i],
                           req.naive, ap.reach[k], impl_->blocker);
    finishAgent(scene_, *grid_, params_, ap);
  }
  union_cache_.clear();
  timing_.states_ms = states_ms;
  timing_.maps_ms = total.elapsedMs();
  timing_.total_ms = timing_.grid_ms + timing_.maps_ms;
}

void PerspectiveEngine::update(const SceneChange& change) {
  Stopwatch total;
  const std::size_t n = grid_->cellCount();
  Bitset touched(n);
  std::vector<bool> agent_full(agents_.size(), false), agent_head(agents_.size(), false);
  std::vector<Aabb> moved_boxes;
  const auto moveEntity = [&](EntityId e) {
    moved_boxes.push_back(impl_->entity_boxes[e.value()]);
    touched |= grid_->updateEntity(scene_, e);
    impl_->collision.updateEntity(scene_, e);
    impl_->entity_boxes[e.value()] = scene_.entityAabb(e);
    moved_boxes.push_back(impl_->entity_boxes[e.value()]);
  };
  for (EntityId e : change.moved_entities) moveEntity(e);
  for (AgentId a : change.moved_agents) {
    moveEntity(scene_.agent(a).entity);
    agent_full[a.value()] = true;
  }
  for (AgentId a : change.head_turned) {
    moveEntity(scene_.agent(a).entity);
    agent_head[a.value()] = true;
  }
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    AgentPerspective& ap = agents_[i];
    const AgentId id = ap.agent;
    // A moved entity near the agent can change where its lean/turn sweeps stop: redo the states.
    Aabb near = scene_.entityAabb(scene_.agent(id).entity);
    const double margin = 1.5;  // > arm + torso length of every built-in agent
    near.min -= Vec3::Constant(margin);
    near.max += Vec3::Constant(margin);
    bool redo_states = agent_full[i] || agent_head[i];
    for (const Aabb& b : moved_boxes)
      if (!b.empty() && b.overlaps(near)) redo_states = true;
    if (redo_states) {
      std::vector<VirtualState> fresh = detail::enumerateStates(scene_, id, impl_->collision, params_, hierarchy_, ap.caps);
      if (agent_full[i]) buildStencils(scene_, id, params_, grid_->cell(), impl_->stencils[i]);
      // States whose pose changed, or a different state list, force a recompute of that state.
      const bool same_list = fresh.size() == ap.states.size() &&
                             std::equal(fresh.begin(), fresh.end(), ap.states.begin(), [](const auto& a, const auto& b) { return a.spec == b.spec; });
      if (!same_list) {
        // Rare (a state became feasible or infeasible): recompute this agent fully.
        ap.states = std::move(fresh);
        ap.see_states.clear();
        ap.reach_states.clear();
        for (std::size_t s = 0; s < ap.states.size(); ++s)
          (ap.states[s].spec->ability == Ability::kSee ? ap.see_states : ap.reach_states).push_back(static_cast<int>(s));
        std::vector<SeeResult> see(ap.states.size());
        detail::computeSee(*grid_, scene_, id, ap.states, ap.see_states, params_, false, see, impl_->see_scratch);
        ap.see.clear();
        for (int s : ap.see_states) ap.see.push_back(std::move(see[static_cast<std::size_t>(s)]));
        ap.reach.assign(ap.reach_states.size(), {});
        for (std::size_t k = 0; k < ap.reach_states.size(); ++k)
          detail::computeReach(*grid_, scene_, id, ap.states[static_cast<std::size_t>(ap.reach_states[k])], impl_->stencils[i], false,
                               ap.reach[k], impl_->blocker);
        finishAgent(scene_, *grid_, params_, ap);
        continue;
      }
      std::vector<int> see_redo;
      for (std::size_t k = 0; k < ap.see_states.size(); ++k) {
        const std::size_t s = static_cast<std::size_t>(ap.see_states[k]);
        const bool pose_changed = !fresh[s].X_WE.isApprox(ap.states[s].X_WE, 1e-12) ||
                                  (fresh[s].X_WE.translation() - ap.states[s].X_WE.translation()).norm() > 1e-12;
        const bool crossed = touched.any() && (touched.countAnd(ap.see[k].visible) > 0 || touched.countAnd(ap.see[k].occluded) > 0);
        // The agent's own cells moved: its rays skip them unmarked, so every fan of its own may change.
        if (pose_changed || crossed || agent_head[i] || agent_full[i]) see_redo.push_back(ap.see_states[k]);
      }
      std::vector<int> reach_redo;
      for (std::size_t k = 0; k < ap.reach_states.size(); ++k) {
        const std::size_t s = static_cast<std::size_t>(ap.reach_states[k]);
        bool changed = fresh[s].p_WS_steps.size() != ap.states[s].p_WS_steps.size();
        for (std::size_t t = 0; !changed && t < fresh[s].p_WS_steps.size(); ++t)
          for (std::size_t h = 0; h < fresh[s].p_WS_steps[t].size(); ++h)
            if ((fresh[s].p_WS_steps[t][h] - ap.states[s].p_WS_steps[t][h]).norm() > 1e-12) changed = true;
        if (changed || agent_full[i]) reach_redo.push_back(static_cast<int>(k));
      }
      ap.states = std::move(fresh);
      see_redo = expandToGroups(ap, see_redo, params_);
      if (!see_redo.empty()) {
        std::vector<SeeResult> see(ap.states.size());
        detail::computeSee(*grid_, scene_, id, ap.states, see_redo, params_, false, see, impl_->see_scratch);
        for (int s : see_redo) {
          const auto k = static_cast<std::size_t>(std::find(ap.see_states.begin(), ap.see_states.end(), s) - ap.see_states.begin());
          ap.see[k] = std::move(see[static_cast<std::size_t>(s)]);
        }
      }
      // Reach states touched by the change in the grid are recomputed below with the others.
      for (std::size_t k = 0; k < ap.reach_states.size(); ++k) {
        bool redo = std::find(reach_redo.begin(), reach_redo.end(), static_cast<int>(k)) != reach_redo.end();
        if (!redo && touched.any()) {
          // Cells the hand can possibly cover: reachable ∪ obstructed.
          for (std::size_t h = 0; h < ap.reach[k].reachable.size() && !redo; ++h)
            redo = touched.countAnd(ap.reach[k].reachable[h]) > 0 || touched.countAnd(ap.reach[k].obstructed[h]) > 0;
        }
        if (redo)
          detail::computeReach(*grid_, scene_, id, ap.states[static_cast<std::size_t>(ap.reach_states[k])], impl_->stencils[i], false,
                               ap.reach[k], impl_->blocker);
      }
      finishAgent(scene_, *grid_, params_, ap);
      continue;
    }
    // States unchanged: only results crossed by changed cells.
    if (!touched.any()) continue;
    std::vector<int> see_redo;
    for (std::size_t k = 0; k < ap.see_states.size(); ++k)
      if (touched.countAnd(ap.see[k].visible) > 0 || touched.countAnd(ap.see[k].occluded) > 0) see_redo.push_back(ap.see_states[k]);
    see_redo = expandToGroups(ap, see_redo, params_);
    if (!see_redo.empty()) {
      std::vector<SeeResult> see(ap.states.size());
      detail::computeSee(*grid_, scene_, id, ap.states, see_redo, params_, false, see, impl_->see_scratch);
      for (int s : see_redo) {
        const auto k = static_cast<std::size_t>(std::find(ap.see_states.begin(), ap.see_states.end(), s) - ap.see_states.begin());
        ap.see[k] = std::move(see[static_cast<std::size_t>(s)]);
      }
    }
    for (std::size_t k = 0; k < ap.reach_states.size(); ++k) {
      bool redo = false;
      for (std::size_t h = 0; h < ap.reach[k].reachable.size() && !redo; ++h)
        redo = touched.countAnd(ap.reach[k].reachable[h]) > 0 || touched.countAnd(ap.reach[k].obstructed[h]) > 0;
      if (redo)
        detail::computeReach(*grid_, scene_, id, ap.states[static_cast<std::size_t>(ap.reach_states[k])], impl_->stencils[i], false,
                             ap.reach[k], impl_->blocker);
    }
    finishAgent(scene_, *grid_, params_, ap);
  }
  union_cache_.clear();
  timing_.maps_ms = total.elapsedMs();
}

const Bitset& PerspectiveEngine::map(AgentId agent, Ability ability, Effort effort, int hand) const {
  const AgentPerspective& ap = agents_.at(agent.value());
  const int L = std::min(static_cast<int>(effort), kMapLevels - 1);
  if (ability == Ability::kSee) return ap.see_maps[static_cast<std::size_t>(L)];
  const auto& per_hand = ap.reach_maps[static_cast<std::size_t>(L)];
  if (hand >= 0) return per_hand.at(static_cast<std::size_t>(hand));
  Bitset u(grid_->cellCount());
  for (const Bitset& b : per_hand) u |= b;
  union_cache_.push_back(std::move(u));
  return union_cache_.back();
}

const Bitset* PerspectiveEngine::stateMap(AgentId agent, Ability ability, const std::string& code, int hand) const {
  const AgentPerspective& ap = agents_.at(agent.value());
  const auto& idx = ability == Ability::kSee ? ap.see_states : ap.reach_states;
  for (std::size_t k = 0; k < idx.size(); ++k) {
    if (ap.states[static_cast<std::size_t>(idx[k])].spec->code != code) continue;
    if (ability == Ability::kSee) return &ap.see[k].visible;
    if (hand >= 0) return &ap.reach[k].reachable.at(static_cast<std::size_t>(hand));
    Bitset u(grid_->cellCount());
    for (const Bitset& b : ap.reach[k].reachable) u |= b;
    union_cache_.push_back(std::move(u));
    return &union_cache_.back();
  }
  return nullptr;
}

const LeastEffort& PerspectiveEngine::leastEffort(AgentId agent, EntityId object, Ability ability) const {
  return agents_.at(agent.value()).least.at(object.value())[ability == Ability::kSee ? 0 : 1];
}

std::vector<AbilityEdge> PerspectiveEngine::abilityGraph() const {
  std::vector<AbilityEdge> edges;
  for (const AgentPerspective& ap : agents_)
    for (EntityId o : objects())
      edges.push_back({ap.agent, o, leastEffort(ap.agent, o, Ability::kSee).effort, leastEffort(ap.agent, o, Ability::kReach).effort});
  return edges;
}

}  // namespace manava::perspective
