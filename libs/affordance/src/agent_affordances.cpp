// Agent–object, object–agent and agent–location affordances (A15–A17).
#include "manava/affordance/agent_affordances.h"

#include <algorithm>
#include <cmath>
#include <queue>

#include "manava/core/yaml_input.h"
#include "manava/perspective/workspace_grid.h"
#include "manava/situation/scene_geometry.h"

namespace manava::affordance {

using perspective::Ability;
using perspective::Effort;

AffordanceParams loadAffordanceParams(const std::filesystem::path& file) {
  return params::readYamlFile<AffordanceParams>(file);
}

std::string handNameOf(const world::Agent& agent) {
  if (agent.isHuman()) return "human";
  for (const auto& n : handNames())
    if (agent.model && agent.model->name == n) return n;
  return "";
}

Bitset placesFor(const perspective::PerspectiveEngine& e, AgentId agent, EntityId entity, bool into, Effort effort) {
  const auto& g = e.grid();
  const Bitset& reach = e.map(agent, Ability::kReach, effort);
  if (!into) return g.supportCellsOf(entity) & reach;
  // Put-into releases the object at the opening: an open-side cell (the layer inside the rim) is a
  // place when the hand reaches it or the cell just above it, where the opening's plane lies when
  // the rim falls on a cell boundary (S11: a 0.35 m bin rim, cells centred 2.5 cm below it).
  Bitset cells(g.cellCount());
  const int top = g.dims()[2] - 1;
  g.openSideCellsOf(entity).forEach([&](std::size_t c) {
    const auto ijk = g.coords(c);
    if (reach.test(c) || (ijk[2] < top && reach.test(g.index(ijk[0], ijk[1], ijk[2] + 1)))) cells.set(c);
  });
  return cells;
}

bool lineFree(const perspective::PerspectiveEngine& e, AgentId agent, const Vec3& p, std::optional<EntityId> ignore) {
  const auto& a = e.scene().agent(agent);
  const auto& grid = e.grid();
  const auto self = static_cast<std::int32_t>(a.entity.value());
  const std::int32_t skip = ignore ? static_cast<std::int32_t>(ignore->value()) : -2;
  std::array<int, 3> target{};
  const bool target_inside = grid.cellOf(p, target);
  for (const auto& arm : a.model->semantics.arms) {
    const Vec3 s = a.X_WL.at(static_cast<std::size_t>(arm.shoulder_link)).translation();
    bool blocked = false;
    perspective::marchSegment(grid, s, p - s, 1.0, [&](std::size_t idx, double) {
      if (target_inside && idx == grid.index(target[0], target[1], target[2])) return false;
      const std::int32_t o = grid.owner(idx);
      if (o != perspective::WorkspaceGrid::kFree && o != self && o != skip) {
        blocked = true;
        return false;
      }
      return true;
    });
    if (!blocked) return true;
  }
  return false;
}

std::optional<double> floorPath(const perspective::PerspectiveEngine& e, AgentId agent, const Vec3& goal_W,
                                const AffordanceParams& p) {
  const auto& grid = e.grid();
  const auto& a = e.scene().agent(agent);
  const auto dims = grid.dims();
  const int nx = dims[0], ny = dims[1];
  const double c = grid.cell();
  const int kmax = std::min(dims[2] - 1, static_cast<int>(std::ceil(p.body_height / c)));
  const auto self = static_cast<std::int32_t>(a.entity.value());
  // Columns with an obstacle between one cell above the floor and the body height.
  std::vector<char> blocked(static_cast<std::size_t>(nx * ny), 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      for (int k = 1; k <= kmax; ++k) {
        const std::int32_t o = grid.owner(grid.index(i, j, k));
        if (o != perspective::WorkspaceGrid::kFree && o != self) {
          blocked[static_cast<std::size_t>(i + nx * j)] = 1;
          break;
        }
      }
  const double r = a.isHuman() ? p.footprint_human : p.footprint_robot;
  const int rc = static_cast<int>(std::ceil(r / c));
  std::vector<char> free(static_cast<std::size_t>(nx * ny), 1);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (!blocked[static_cast<std::size_t>(i + nx * j)]) continue;
      for (int dj = -rc; dj <= rc; ++dj)
        for (int di = -rc; di <= rc; ++di)
          if ((di * di + dj * dj) * c * c <= r * r && i + di >= 0 && j + dj >= 0 && i + di < nx && j + dj < ny)
            free[static_cast<std::size_t>(i + di + nx * (j + dj))] = 0;
    }
  std::array<int, 3> s{}, g{};
  Vec3 start = a.X_WB.translation();
  start.z() = 0.5 * c;
  Vec3 goal = goal_W;
  goal.z() = 0.5 * c;
  if (!grid.cellOf(start, s) || !grid.cellOf(goal, g)) return std::nullopt;
  if (!free[static_cast<std::size_t>(g[0] + nx * g[1])]) return std::nullopt;
  // Dijkstra on 8-connected cells; the start cell counts as free (the agent stands there).
  std::vector<double> dist(free.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const int si = s[0] + nx * s[1], gi = g[0] + nx * g[1];
  dist[static_cast<std::size_t>(si)] = 0.0;
  open.push({0.0, si});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[static_cast<std::size_t>(u)]) continue;
    if (u == gi) return d;
    const int ui = u % nx, uj = u / nx;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int vi = ui + di, vj = uj + dj;
        if ((!di && !dj) || vi < 0 || vj < 0 || vi >= nx || vj >= ny) continue;
        const int v = vi + nx * vj;
        if (!free[static_cast<std::size_t>(v)]) continue;
        const double nd = d + c * std::sqrt(static_cast<double>(di * di + dj * dj));
        if (nd < dist[static_cast<std::size_t>(v)]) {
          dist[static_cast<std::size_t>(v)] = nd;
          open.push({nd, v});
        }
      }
  }
  return std::nullopt;
}

std::vector<std::optional<Hold>> heldObjects(const world::Scene& scene) {
  const situation::SituationParams& sp = situation::defaultSituationParams();
  const situation::SceneGeometry geom(scene, sp);
  std::vector<std::optional<Hold>> held(scene.entities().size());
  for (std::size_t k = 0; k < scene.entities().size(); ++k) {
    if (scene.entities()[k].kind == world::EntityKind::Agent) continue;
    const EntityId o(static_cast<std::uint32_t>(k));
    // The same rule as situation's isInHandOf: resting on nothing (no support within on_gap below,
    // not on the floor) and touching a hand.
    const situation::SweepHit down = geom.sweepDown(o);
    const bool on = down.entity.valid() && down.gap <= sp.objects.on_gap;
    const double floor_gap = geom.hull(o).box.min.z() - sp.objects.floor_height;
    const bool on_floor =
        !on && floor_gap <= sp.objects.on_gap && (!down.entity.valid() || down.gap >= floor_gap - 1e-6);
    if (on || on_floor) continue;
    for (std::size_t a = 0; a < scene.agents().size() && !held[k]; ++a) {
      const AgentId ag(static_cast<std::uint32_t>(a));
      const auto& arms = scene.agent(ag).model->semantics.arms;
      for (std::size_t arm = 0; arm < arms.size() && !held[k]; ++arm) {
        const auto& touch = geom.contacts(ag, static_cast<int>(arm));
        if (std::find(touch.begin(), touch.end(), o) != touch.end()) held[k] = Hold{ag, static_cast<int>(arm)};
      }
    }
  }
  return held;
}

int matchingHoldGrasp(const world::Scene& scene, const Hold& hold, EntityId object, const HandModel& hand,
                      const ObjectProperties& props, double tolerance, double max_angle) {
  const auto& holder = scene.agent(hold.agent);
  const int link = holder.model->semantics.arms.at(static_cast<std::size_t>(hold.arm)).hand_link;
  const Vec3 p_OH = scene.entity(object).X_WE.inverse() * holder.X_WL.at(static_cast<std::size_t>(link)).translation();
  // The hand's actual approach: from its hand link towards the nearest object surface (the
  // negative gradient of the distance to the shape; for meshes, towards the nearest point of the
  // object's bounds). A grasp matches only if its approach is within `max_angle` of it, so a pinch
  // whose palm face happens to lie near the palm but approaches from elsewhere is not taken.
  const auto& ent = scene.entity(object);
  const Pose X_WO = ent.X_WE;
  Vec3 approach_O = Vec3::Zero();
  const Vec3 p_WH = X_WO * p_OH;
  if (std::isfinite(situation::primitiveDistance(ent.shape, X_WO, p_WH))) {
    const double h = 1e-4;
    Vec3 grad;
    for (int k = 0; k < 3; ++k) {
      const Vec3 dk = h * Vec3::Unit(k);
      grad[k] = situation::primitiveDistance(ent.shape, X_WO, p_WH + dk) -
                situation::primitiveDistance(ent.shape, X_WO, p_WH - dk);
    }
    approach_O = -(X_WO.linear().transpose() * grad);
  } else {
    const Aabb b = world::shapeAabb(ent.shape, Pose::Identity());
    approach_O = p_OH.cwiseMax(b.min).cwiseMin(b.max) - p_OH;
  }
  if (approach_O.norm() < 1e-12) return -1;  // the hand link is inside the object
  approach_O.normalize();
  const double cos_max = std::cos(max_angle);
  int best = -1;
  double best_d = tolerance;
  for (std::size_t g = 0; g < props.grasps.size(); ++g) {
    const Grasp& gr = props.grasps[g];
    if (gr.X_OG.linear().col(0).dot(approach_O) < cos_max) continue;
    const double d = (handLinkPose(hand, gr).translation() - p_OH).norm();
    if (d <= best_d) best = static_cast<int>(g), best_d = d;
  }
  return best;
}

namespace {

// The first grasp (best quality first) accepted by `keep` whose hand boxes touch no other entity
// (agents excepted) at the object's pose.
template <class Keep>
int graspInPlace(const perspective::PerspectiveEngine& e, const HandModel& hand, const ObjectProperties& props,
                 EntityId object, std::map<std::size_t, std::unique_ptr<ObjectGeometry>>& geoms, Keep&& keep) {
  const auto& scene = e.scene();
  const Pose X_WO = scene.entity(object).X_WE;
  for (std::size_t gi = 0; gi < props.grasps.size(); ++gi) {
    const Grasp& g = props.grasps[gi];
    if (!keep(g)) continue;
    const auto boxes = handBoxes(hand, hand.modes.at(g.mode), g.opening, g.depth);
    Aabb hb;
    for (const auto& b : boxes)
      for (int corner = 0; corner < 8; ++corner) {
        const Vec3 s((corner & 1) ? 0.5 : -0.5, (corner & 2) ? 0.5 : -0.5, (corner & 4) ? 0.5 : -0.5);
        hb.extend(X_WO * g.X_OG * b.X_GB * Vec3(s.cwiseProduct(b.size)));
      }
    bool hit = false;
    for (std::size_t k = 0; k < scene.entities().size() && !hit; ++k) {
      const auto& other = scene.entities()[k];
      if (k == object.value() || other.kind == world::EntityKind::Agent) continue;
      if (!scene.entityAabb(EntityId(static_cast<std::uint32_t>(k))).overlaps(hb)) continue;
      auto& geom = geoms[k];
      if (!geom) geom = std::make_unique<ObjectGeometry>(other.shape);
      hit = geom->collides(boxes, other.X_WE.inverse() * X_WO * g.X_OG);
    }
    if (!hit) return static_cast<int>(gi);
  }
  return -1;
}

}  // namespace

AgentAffordances agentAffordances(const perspective::PerspectiveEngine& e, ObjectDatabase& db, AgentId agent,
                                  const AffordanceParams& p) {
  const auto& scene = e.scene();
  const auto& a = scene.agent(agent);
  const auto& caps = e.agent(agent).caps;
  AgentAffordances out;
  out.agent = agent;
  const std::string hand = handNameOf(a);
  std::map<std::size_t, std::unique_ptr<ObjectGeometry>> geoms;
  const std::vector<std::optional<Hold>> held = heldObjects(scene);
  for (EntityId obj : e.objects()) {
    const auto& ent = scene.entity(obj);
    ObjectAffordance oa;
    oa.object = obj;
    oa.see = e.leastEffort(agent, obj, Ability::kSee).effort;
    oa.reach = e.leastEffort(agent, obj, Ability::kReach).effort;
    oa.weight_kg = ent.props.weight_kg;
    const std::string model = a.isHuman() ? "human" : (a.model ? a.model->name : "");
    oa.limit_kg = p.carry_limit_kg.count(model) ? p.carry_limit_kg.at(model) : 0.0;
    const bool seen = oa.see <= caps.see && oa.see <= Effort::kWholeBody;
    const bool reached = oa.reach <= caps.reach && oa.reach <= Effort::kWholeBody;
    const std::optional<Hold>& hold = held[obj.value()];
    const bool own_hand = hold && hold->agent == agent;
    if (hold && !own_hand) oa.holder = hold->agent, oa.holder_arm = hold->arm;
    const std::string holder_hand = oa.holder ? handNameOf(scene.agent(*oa.holder)) : "";
    if (!hand.empty() && ent.props.graspable) {
      const HandModel& hm = db.hand(hand);
      const auto& props = db.get(ent.shape, hand, scene.name + "." + ent.name);
      oa.grasps = static_cast<int>(props.grasps.size());
      if (!oa.holder) {
        oa.grasp = graspInPlace(e, hm, props, obj, geoms, [](const Grasp&) { return true; });
      } else if (!holder_hand.empty()) {
        // Take from another agent's hand: a grasp of this hand simultaneously compatible (Eq. 7.5)
        // with the holder's grasp that matches its hold, and free of everything but the agents.
        const HandModel& hh = db.hand(holder_hand);
        const auto& hprops = db.get(ent.shape, holder_hand, scene.name + "." + ent.name);
        oa.holder_grasp = matchingHoldGrasp(scene, *hold, obj, hh, hprops, p.hold_match, p.hold_match_angle);
        if (oa.holder_grasp >= 0) {
          const Grasp& held_by = hprops.grasps[static_cast<std::size_t>(oa.holder_grasp)];
          oa.grasp = graspInPlace(e, hm, props, obj, geoms,
                                  [&](const Grasp& g) { return simultaneouslyCompatible(hh, held_by, hm, g); });
        }
      }
    }
    oa.take = oa.grasp >= 0 && seen && reached && !own_hand;
    if (own_hand)
      oa.why_not.push_back("already in the agent's own hand");
    else if (hand.empty())
      oa.why_not.push_back("no hand model for this agent");
    else if (!ent.props.graspable)
      oa.why_not.push_back("not graspable");
    else if (oa.grasps == 0)
      oa.why_not.push_back("no grasp of the hand fits the object");
    else if (oa.holder && holder_hand.empty())
      oa.why_not.push_back("held by an agent without a hand model");
    else if (oa.holder && oa.holder_grasp < 0)
      oa.why_not.push_back("no grasp of the holder's hand matches its hold");
    else if (oa.holder && oa.grasp < 0)
      oa.why_not.push_back("no grasp compatible with the holder's grasp is free");
    else if (oa.grasp < 0)
      oa.why_not.push_back("every grasp collides at the object's place");
    if (!seen) oa.why_not.push_back("not visible within the see cap");
    if (!reached) oa.why_not.push_back("not reachable within the reach cap");
    const bool hidden = oa.see > Effort::kWholeBody;
    bool blocked = true;
    e.grid().cellsOf(obj).forEach([&](std::size_t idx) {
      if (blocked && lineFree(e, agent, e.grid().center(idx), obj)) blocked = false;
    });
    oa.point = !hidden && !blocked;
    if (hidden) oa.why_not.push_back("hidden (point)");
    if (blocked) oa.why_not.push_back("blocked from the shoulder (point)");
    oa.carry = oa.grasps > 0 && oa.weight_kg <= oa.limit_kg;
    if (oa.grasps > 0 && oa.weight_kg > oa.limit_kg) oa.why_not.push_back("too heavy to carry");
    out.objects.push_back(std::move(oa));
  }
  for (std::size_t k = 0; k < scene.entities().size(); ++k) {
    const EntityId id(static_cast<std::uint32_t>(k));
    if (scene.entities()[k].kind == world::EntityKind::Agent) continue;
    for (bool into : {false, true}) {
      const Bitset& all = into ? e.grid().openSideCellsOf(id) : e.grid().supportCellsOf(id);
      if (all.none()) continue;
      PlaceAffordance pa;
      pa.entity = id;
      pa.into = into;
      for (int l = 1; l < perspective::kMapLevels; ++l) {
        if (static_cast<Effort>(l) > caps.reach) break;
        Bitset cells = placesFor(e, agent, id, into, static_cast<Effort>(l));
        if (cells.any()) {
          pa.effort = static_cast<Effort>(l);
          pa.cells = cells.count();
          pa.places = std::move(cells);
          break;
        }
      }
      out.places.push_back(std::move(pa));
      // Agent–location: the centre of the entity's top (or opening), lowered to the floor for move-to.
      Vec3 mean = Vec3::Zero();
      all.forEach([&](std::size_t idx) { mean += e.grid().center(idx); });
      mean /= static_cast<double>(all.count());
      LocationAffordance la;
      la.entity = id;
      la.p_W = mean;
      la.point_to = lineFree(e, agent, mean);
      const Aabb box = scene.entityAabb(id);
      Vec3 dir = a.X_WB.translation() - box.center();
      dir.z() = 0.0;
      if (dir.norm() < 1e-9) dir = Vec3::UnitX();
      dir.normalize();
      const Vec3 half = 0.5 * box.size();
      const double to_edge = std::min(std::abs(dir.x()) > 1e-9 ? half.x() / std::abs(dir.x()) : 1e9,
                                      std::abs(dir.y()) > 1e-9 ? half.y() / std::abs(dir.y()) : 1e9);
      const double r = a.isHuman() ? p.footprint_human : p.footprint_robot;
      la.floor_W = box.center() + dir * (to_edge + r + e.grid().cell());
      la.floor_W.z() = 0.0;
      if (auto d = floorPath(e, agent, la.floor_W, p)) la.move_to = true, la.path_m = *d;
      out.locations.push_back(la);
    }
  }
  return out;
}

nlohmann::json agentAffordancesJson(const AgentAffordances& a, const perspective::PerspectiveEngine& e) {
  const auto& scene = e.scene();
  const auto& h = e.hierarchy();
  nlohmann::json j;
  j["agent"] = scene.agent(a.agent).name;
  auto& os = j["objects"] = nlohmann::json::array();
  for (const auto& o : a.objects)
    os.push_back({{"id", scene.entity(o.object).name},
                  {"take", o.take},
                  {"point", o.point},
                  {"carry", o.carry},
                  {"efforts", {{"see", h.name(Ability::kSee, o.see)}, {"reach", h.name(Ability::kReach, o.reach)}}},
                  {"grasp", o.grasp},
                  {"grasps", o.grasps},
                  {"weight_kg", o.weight_kg},
                  {"limit_kg", o.limit_kg},
                  {"held_by", o.holder ? nlohmann::json(scene.agent(*o.holder).name) : nlohmann::json(nullptr)},
                  {"holder_grasp", o.holder_grasp},
                  {"why_not", o.why_not}});
  auto& ps = j["places"] = nlohmann::json::array();
  for (const auto& p : a.places)
    ps.push_back({{"id", scene.entity(p.entity).name},
                  {"kind", p.into ? "put-into" : "put-onto"},
                  {"effort", h.name(Ability::kReach, p.effort)},
                  {"cells", p.cells}});
  auto& ls = j["locations"] = nlohmann::json::array();
  for (const auto& l : a.locations) {
    auto r = [](double x) { return std::round(x * 1e4) / 1e4; };
    ls.push_back({{"id", scene.entity(l.entity).name},
                  {"xyz", {r(l.p_W.x()), r(l.p_W.y()), r(l.p_W.z())}},
                  {"floor_xyz", {r(l.floor_W.x()), r(l.floor_W.y()), 0.0}},
                  {"move_to", l.move_to},
                  {"path_m", r(l.path_m)},
                  {"point_to", l.point_to}});
  }
  return j;
}

}  // namespace manava::affordance
