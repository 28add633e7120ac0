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
  for (const world::Entity& e : scene.entities()) impl_->synced_pose.push_back(e.X_WE);
  for (const world::Agent& a : scene.agents()) impl_->synced_agent.emplace_back(a.X_WB, a.q);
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

/// The agent's reach stencils, rebuilt only when radius, base yaw, window or grid changed.
void buildStencils(const world::Scene& scene, AgentId id, const PerspectiveParams& params, const WorkspaceGrid& grid,
                   std::vector<detail::ReachStencil>& out) {
  const world::Agent& a = scene.agent(id);
  const double yaw = detail::baseYaw(a.X_WB);
  const ReachWindow w = detail::windowFor(params, a);
  const auto& arms = a.model->semantics.arms;
  out.resize(arms.size());
  for (std::size_t h = 0; h < arms.size(); ++h) {
    const double radius = arms[h].reach_length * params.reach_scale;
    const bool right = arms[h].side != "left";
    detail::ReachStencil& st = out[h];
    if (!st.entries.empty() && st.radius == radius && st.yaw == yaw && st.cell == grid.cell() &&
        st.back == w.back_rad && st.front == w.front_rad && st.right == right)
      continue;
    st = detail::buildStencil(radius, grid.cell(), yaw, w, right, grid.dims());
  }
}

/// Recomputes maps and least efforts of one agent from its per-state results.
void finishAgent(const world::Scene& scene, const WorkspaceGrid& grid, const PerspectiveParams& params,
                 AgentPerspective& ap, bool rebuild_maps = true) {
  const std::size_t n = grid.cellCount(), ne = scene.entities().size();
  const world::Agent& agent = scene.agent(ap.agent);
  const std::size_t arms = agent.model->semantics.arms.size();
  if (rebuild_maps) {
    // Cleared in place when the sizes match: no allocation on a warm recomputation.
    const auto reset = [n](Bitset& b) {
      if (b.size() != n)
        b = Bitset(n);
      else
        b.clear();
    };
    for (int L = 0; L < kMapLevels; ++L) {
      reset(ap.see_maps[static_cast<std::size_t>(L)]);
      auto& per_hand = ap.reach_maps[static_cast<std::size_t>(L)];
      per_hand.resize(arms);
      for (Bitset& b : per_hand) reset(b);
    }
    for (std::size_t k = 0; k < ap.see_states.size(); ++k) {
      const int L = static_cast<int>(ap.states[static_cast<std::size_t>(ap.see_states[k])].spec->level);
      for (int M = L; M < kMapLevels; ++M) ap.see_maps[static_cast<std::size_t>(M)] |= ap.see[k].visible;
    }
    for (std::size_t k = 0; k < ap.reach_states.size(); ++k) {
      const int L = static_cast<int>(ap.states[static_cast<std::size_t>(ap.reach_states[k])].spec->level);
      for (int M = L; M < kMapLevels; ++M)
        for (std::size_t h = 0; h < arms; ++h)
          ap.reach_maps[static_cast<std::size_t>(M)][h] |= ap.reach[k].reachable[h];
    }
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
        lr.hands = {lr.hand};
      }
    }
    for (std::size_t k = 0; k < ap.reach_states.size() && lr.state.empty(); ++k) {
      const VirtualState& vs = ap.states[static_cast<std::size_t>(ap.reach_states[k])];
      std::vector<std::pair<double, int>> reaching;
      for (std::size_t h = 0; h < arms; ++h) {
        const ObjectReach& orr = ap.reach[k].objects[h][e];
        if (orr.status == ReachStatus::kReachable) reaching.emplace_back(orr.distance, static_cast<int>(h));
        if (orr.status == ReachStatus::kObstructed && lr.blockers.empty()) lr.blockers = orr.obstructors;
      }
      if (!reaching.empty()) {
        // Every hand that reaches at this effort, the nearest first (ties: model order).
        std::stable_sort(reaching.begin(), reaching.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        lr.effort = vs.spec->level;
        lr.actions = vs.spec->actions;
        lr.state = vs.spec->code;
        for (const auto& [d, h] : reaching) lr.hands.push_back(h);
        lr.hand = lr.hands.front();
      }
    }
  }
}

}  // namespace

void PerspectiveEngine::recomputeReach(std::size_t i, bool naive) {
  AgentPerspective& ap = agents_[i];
  detail::ReachCache& cache = impl_->reach_cache[i];
  cache.clear();
  cache.valid = !naive;
  ap.reach.resize(ap.reach_states.size());
  const detail::ReachContext ctx{*grid_, scene_, ap.agent, impl_->stencils[i], impl_->entity_cells};
  for (std::size_t k = 0; k < ap.reach_states.size(); ++k) {
    const VirtualState& vs = ap.states[static_cast<std::size_t>(ap.reach_states[k])];
    if (naive) {
      const detail::ExactContext ectx{scene_, ap.agent, params_, impl_->caster, impl_->samples};
      ReachResult& r = ap.reach[k];
      detail::exactReachMap(ectx, *grid_, vs, r);
      r.objects.assign(r.reachable.size(), std::vector<ObjectReach>(scene_.entities().size()));
      for (std::size_t h = 0; h < r.reachable.size(); ++h)
        for (std::size_t e = 0; e < scene_.entities().size(); ++e)
          r.objects[h][e].reachable_cells = static_cast<int>(impl_->entity_cells[e].countAnd(r.reachable[h]));
    } else
      detail::computeReach(ctx, vs, k, cache, ap.reach[k]);
  }
  refreshReachObjects(i);
}

void PerspectiveEngine::refreshSeeObjects(std::size_t i) {
  AgentPerspective& ap = agents_[i];
  const detail::ExactContext ctx{scene_, ap.agent, params_, impl_->caster, impl_->samples};
  for (std::size_t k = 0; k < ap.see_states.size(); ++k)
    detail::exactSeeObjects(ctx, ap.states[static_cast<std::size_t>(ap.see_states[k])], ap.see[k]);
}

void PerspectiveEngine::refreshReachObjects(std::size_t i) {
  AgentPerspective& ap = agents_[i];
  const detail::ExactContext ctx{scene_, ap.agent, params_, impl_->caster, impl_->samples};
  detail::ExactReachCache& cache = impl_->exact_reach[i];
  cache.clear();
  for (std::size_t k = 0; k < ap.reach_states.size(); ++k)
    detail::exactReachObjects(ctx, ap.states[static_cast<std::size_t>(ap.reach_states[k])], cache, ap.reach[k]);
}

void PerspectiveEngine::recomputeSee(std::size_t i, bool naive) {
  AgentPerspective& ap = agents_[i];
  // Results indexed by state while computing (reusing the previous bitsets), then by position.
  std::vector<SeeResult> see(ap.states.size());
  for (std::size_t k = 0; k < ap.see_states.size() && k < ap.see.size(); ++k)
    see[static_cast<std::size_t>(ap.see_states[k])] = std::move(ap.see[k]);
  const detail::SeeContext ctx{*grid_, scene_, ap.agent, params_, impl_->entity_cells};
  detail::SeeFans& fans = impl_->see_fans[i];
  if (naive) {
    const detail::ExactContext ectx{scene_, ap.agent, params_, impl_->caster, impl_->samples};
    for (int w : ap.see_states) {
      SeeResult& r = see[static_cast<std::size_t>(w)];
      detail::exactSeeMap(ectx, *grid_, ap.states[static_cast<std::size_t>(w)], r);
      r.objects.assign(scene_.entities().size(), ObjectSee{});
      for (std::size_t e = 0; e < scene_.entities().size(); ++e)
        r.objects[e].visible_cells = static_cast<int>(impl_->entity_cells[e].countAnd(r.visible));
    }
    fans.valid = false;
  } else {
    detail::computeSee(ctx, ap.states, ap.see_states, see, impl_->see_scratch, fans);
  }
  ap.see.resize(ap.see_states.size());
  for (std::size_t k = 0; k < ap.see_states.size(); ++k)
    ap.see[k] = std::move(see[static_cast<std::size_t>(ap.see_states[k])]);
  refreshSeeObjects(i);
}

void PerspectiveEngine::recomputeAgent(std::size_t i, std::vector<VirtualState> states, bool naive) {
  AgentPerspective& ap = agents_[i];
  ap.states = std::move(states);
  ap.see_states.clear();
  ap.reach_states.clear();
  for (std::size_t s = 0; s < ap.states.size(); ++s)
    (ap.states[s].spec->ability == Ability::kSee ? ap.see_states : ap.reach_states).push_back(static_cast<int>(s));
  recomputeSee(i, naive);
  recomputeReach(i, naive);
  finishAgent(scene_, *grid_, params_, ap);
}

void PerspectiveEngine::syncScene() {
  // Entities moved in the scene since the grid, collision and ray structures were last updated
  // (moves not passed to update()): a full computation starts from the scene as it is now, like
  // a fresh engine.
  std::vector<bool> moved(scene_.entities().size(), false);
  for (std::size_t e = 0; e < scene_.entities().size(); ++e)
    moved[e] = !(scene_.entities()[e].X_WE.matrix() == impl_->synced_pose[e].matrix());
  for (std::size_t i = 0; i < scene_.agents().size(); ++i) {
    const world::Agent& a = scene_.agents()[i];
    const auto& [X, q] = impl_->synced_agent[i];
    if (!(a.X_WB.matrix() == X.matrix()) || a.q.size() != q.size() || a.q != q) moved[a.entity.value()] = true;
  }
  for (std::size_t e = 0; e < moved.size(); ++e)
    if (moved[e]) syncEntity(EntityId(static_cast<std::uint32_t>(e)));
}

void PerspectiveEngine::syncEntity(EntityId e) {
  grid_->updateEntity(scene_, e);
  impl_->collision.updateEntity(scene_, e);
  impl_->caster.updateEntity(scene_, e);
  impl_->synced_pose[e.value()] = scene_.entity(e).X_WE;
  for (std::size_t i = 0; i < scene_.agents().size(); ++i)
    if (scene_.agents()[i].entity == e) impl_->synced_agent[i] = {scene_.agents()[i].X_WB, scene_.agents()[i].q};
}

void PerspectiveEngine::computeAll(const ComputeRequest& req) {
  Stopwatch total;
  double states_ms = 0;
  syncScene();
  impl_->entity_boxes.clear();
  impl_->entity_cells.resize(scene_.entities().size());
  for (std::size_t e = 0; e < scene_.entities().size(); ++e) {
    const EntityId eid(static_cast<std::uint32_t>(e));
    impl_->entity_boxes.push_back(scene_.entityAabb(eid));
    impl_->entity_cells[e].build(grid_->cellsOf(eid));
    impl_->samples.build(scene_, eid);
  }
  impl_->reach_cache.resize(agents_.size());
  impl_->exact_reach.resize(agents_.size());
  impl_->see_fans.resize(agents_.size());
  impl_->swept.resize(agents_.size());
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    Stopwatch st;
    std::vector<VirtualState> states = detail::enumerateStates(scene_, agents_[i].agent, impl_->collision, params_,
                                                               hierarchy_, agents_[i].caps, &impl_->swept[i]);
    buildStencils(scene_, agents_[i].agent, params_, *grid_, impl_->stencils[i]);
    states_ms += st.elapsedMs();
    recomputeAgent(i, std::move(states), req.naive);
  }
  union_of_.clear();
  timing_.states_ms = states_ms;
  timing_.maps_ms = total.elapsedMs();
  timing_.total_ms = timing_.grid_ms + timing_.maps_ms;
}

namespace {
bool sameStates(const std::vector<VirtualState>& a, const std::vector<VirtualState>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t s = 0; s < a.size(); ++s) {
    if (a[s].spec != b[s].spec || a[s].p_WS_steps != b[s].p_WS_steps || a[s].q != b[s].q) return false;
    if (!(a[s].X_WE.matrix() == b[s].X_WE.matrix()) || !(a[s].X_WB.matrix() == b[s].X_WB.matrix())) return false;
  }
  return true;
}
}  // namespace

void PerspectiveEngine::update(const SceneChange& change) {
  Stopwatch total;
  const std::size_t n = grid_->cellCount();
  Bitset touched(n);
  std::vector<bool> agent_full(agents_.size(), false);
  std::vector<Aabb> moved_boxes;
  std::vector<EntityId> moved;
  const auto moveEntity = [&](EntityId e) {
    moved.push_back(e);
    moved_boxes.push_back(impl_->entity_boxes[e.value()]);
    touched |= grid_->updateEntity(scene_, e);
    impl_->collision.updateEntity(scene_, e);
    impl_->caster.updateEntity(scene_, e);
    impl_->synced_pose[e.value()] = scene_.entity(e).X_WE;
    for (std::size_t i = 0; i < scene_.agents().size(); ++i)
      if (scene_.agents()[i].entity == e) impl_->synced_agent[i] = {scene_.agents()[i].X_WB, scene_.agents()[i].q};
    impl_->samples.build(scene_, e);
    impl_->entity_boxes[e.value()] = scene_.entityAabb(e);
    impl_->entity_cells[e.value()].build(grid_->cellsOf(e));
    moved_boxes.push_back(impl_->entity_boxes[e.value()]);
  };
  for (EntityId e : change.moved_entities) moveEntity(e);
  // A moved agent or a turned head: that agent is recomputed (its own cells, which its rays and
  // hands skip, moved with it); the others see its cells change like any object's.
  for (AgentId a : change.moved_agents) {
    moveEntity(scene_.agent(a).entity);
    agent_full[a.value()] = true;
  }
  for (AgentId a : change.head_turned) {
    moveEntity(scene_.agent(a).entity);
    agent_full[a.value()] = true;
  }
  std::vector<std::size_t> touched_cells;
  Aabb tbox;
  const world::Workspace& ws = grid_->workspace();
  touched.forEach([&](std::size_t c) {
    touched_cells.push_back(c);
    const auto ijk = grid_->coords(c);
    const Vec3 lo = ws.min + ws.cell * Vec3(ijk[0], ijk[1], ijk[2]);
    tbox.extend(lo);
    tbox.extend(lo + Vec3::Constant(ws.cell));
  });
  tbox.min -= Vec3::Constant(1e-6);
  tbox.max += Vec3::Constant(1e-6);
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    AgentPerspective& ap = agents_[i];
    const AgentId id = ap.agent;
    // The collision-limited sweeps only change when a moved entity enters or leaves the volume the
    // upper torso swept through (old or new bounds overlapping it).
    bool redo_states = agent_full[i];
    Aabb swept = impl_->swept[i];
    swept.min -= Vec3::Constant(1e-3);
    swept.max += Vec3::Constant(1e-3);
    for (const Aabb& b : moved_boxes)
      if (!b.empty() && b.overlaps(swept)) redo_states = true;
    if (redo_states) {
      std::vector<VirtualState> fresh =
          detail::enumerateStates(scene_, id, impl_->collision, params_, hierarchy_, ap.caps, &impl_->swept[i]);
      if (agent_full[i]) buildStencils(scene_, id, params_, *grid_, impl_->stencils[i]);
      if (agent_full[i] || !sameStates(fresh, ap.states)) {
        recomputeAgent(i, std::move(fresh), false);
        continue;
      }
    }
    if (touched_cells.empty()) {
      // Nothing changed cells, but shapes moved: the exact object verdicts may change.
      if (!moved.empty()) {
        refreshSeeObjects(i);
        refreshReachObjects(i);
        finishAgent(scene_, *grid_, params_, ap, false);
      }
      continue;
    }
    // See: only rays crossing the changed cells.
    detail::SeeFans& fans = impl_->see_fans[i];
    // Cells the agent shares with a moved entity change whether its own rays skip them: recompute.
    const bool self_touched = impl_->entity_cells[scene_.agent(id).entity.value()].intersects(touched);
    bool see_ok = fans.valid && !self_touched;
    bool bits_changed = true;
    if (see_ok) {
      std::vector<SeeResult*> result_of(ap.states.size(), nullptr);
      for (std::size_t k = 0; k < ap.see_states.size(); ++k)
        result_of[static_cast<std::size_t>(ap.see_states[k])] = &ap.see[k];
      std::vector<int> changed;
      const detail::SeeContext ctx{*grid_, scene_, id, params_, impl_->entity_cells};
      see_ok = detail::updateSee(ctx, tbox, fans, impl_->see_scratch, result_of, changed);
      bits_changed = !changed.empty();
      // The moved entities' own cells changed: their visible cell counts in every state.
      for (SeeResult& r : ap.see)
        for (EntityId e : moved)
          r.objects[e.value()].visible_cells = static_cast<int>(impl_->entity_cells[e.value()].countAnd(r.visible));
    }
    if (!see_ok) {
      recomputeSee(i, false);
      bits_changed = true;
    }
    // Reach: only stencil cells whose line crosses the changed cells.
    if (impl_->reach_cache[i].valid) {
      const detail::ReachContext ctx{*grid_, scene_, id, impl_->stencils[i], impl_->entity_cells};
      if (detail::updateReach(ctx, touched_cells, moved, impl_->reach_cache[i], ap.reach)) bits_changed = true;
    } else {
      recomputeReach(i, false);
      bits_changed = true;
    }
    // Object verdicts are exact (rays against the shapes): recomputed for every state.
    if (see_ok) refreshSeeObjects(i);
    if (impl_->reach_cache[i].valid) refreshReachObjects(i);
    // Maps are unions of state bits: rebuilt only when some bit changed; least efforts always.
    finishAgent(scene_, *grid_, params_, ap, bits_changed);
  }
  union_of_.clear();
  timing_.maps_ms = total.elapsedMs();
}

const Bitset& PerspectiveEngine::map(AgentId agent, Ability ability, Effort effort, int hand) const {
  const AgentPerspective& ap = agents_.at(agent.value());
  const int L = std::min(static_cast<int>(effort), kMapLevels - 1);
  if (ability == Ability::kSee) return ap.see_maps[static_cast<std::size_t>(L)];
  const auto& per_hand = ap.reach_maps[static_cast<std::size_t>(L)];
  if (hand >= 0) return per_hand.at(static_cast<std::size_t>(hand));
  // Any hand: one union per (agent, level), made on first use and kept until the next change.
  return unionOf(agent.value() * 1024 + static_cast<std::size_t>(L), per_hand);
}

const Bitset& PerspectiveEngine::unionOf(std::size_t key, const std::vector<Bitset>& parts) const {
  auto it = union_of_.find(key);
  if (it != union_of_.end()) return it->second;
  Bitset u(grid_->cellCount());
  for (const Bitset& b : parts) u |= b;
  return union_of_.emplace(key, std::move(u)).first->second;
}

std::size_t PerspectiveEngine::cachedUnionCount() const { return union_of_.size(); }

const Bitset* PerspectiveEngine::stateMap(AgentId agent, Ability ability, const std::string& code, int hand) const {
  const AgentPerspective& ap = agents_.at(agent.value());
  const auto& idx = ability == Ability::kSee ? ap.see_states : ap.reach_states;
  for (std::size_t k = 0; k < idx.size(); ++k) {
    if (ap.states[static_cast<std::size_t>(idx[k])].spec->code != code) continue;
    if (ability == Ability::kSee) return &ap.see[k].visible;
    if (hand >= 0) return &ap.reach[k].reachable.at(static_cast<std::size_t>(hand));
    return &unionOf(agent.value() * 1024 + kMapLevels + k, ap.reach[k].reachable);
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
      edges.push_back({ap.agent, o, leastEffort(ap.agent, o, Ability::kSee).effort,
                       leastEffort(ap.agent, o, Ability::kReach).effort});
  return edges;
}

}  // namespace manava::perspective
