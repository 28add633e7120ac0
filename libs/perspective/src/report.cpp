// JSON and PLY output of the perspective engine.
#include "manava/perspective/report.h"

#include <fmt/format.h>

#include <algorithm>

#include "manava/core/file_io.h"

namespace manava::perspective {

namespace {
nlohmann::json names(const world::Scene& s, const std::vector<EntityId>& ids) {
  nlohmann::json a = nlohmann::json::array();
  for (EntityId e : ids) a.push_back(s.entity(e).name);
  return a;
}
}  // namespace

nlohmann::json perspectiveJson(const PerspectiveEngine& engine, const ReportRequest& req) {
  const world::Scene& scene = engine.scene();
  const EffortHierarchy& h = engine.hierarchy();
  nlohmann::json j;
  j["scene"] = scene.name;
  j["grid"] = {{"dims", engine.grid().dims()},
               {"cell", engine.grid().cell()},
               {"cells", engine.grid().cellCount()},
               {"support_cells", engine.grid().supportCells().count()},
               {"open_side_cells", engine.grid().openSideCells().count()}};
  j["agents"] = nlohmann::json::array();
  for (const AgentPerspective& ap : engine.agents()) {
    if (req.agent && *req.agent != ap.agent) continue;
    const world::Agent& agent = scene.agent(ap.agent);
    nlohmann::json ja;
    ja["id"] = agent.name;
    ja["max_effort"] = {{"see", h.name(Ability::kSee, ap.caps.see)}, {"reach", h.name(Ability::kReach, ap.caps.reach)}};
    ja["states"] = nlohmann::json::array();
    for (std::size_t si = 0; si < ap.states.size(); ++si) {
      const VirtualState& vs = ap.states[si];
      nlohmann::json js = {{"code", vs.spec->code},
                           {"ability", abilityName(vs.spec->ability)},
                           {"effort", h.name(vs.spec->ability, vs.spec->level)},
                           {"actions", vs.spec->actions},
                           {"lean_deg", rad2deg(vs.lean_rad)},
                           {"turn_deg", rad2deg(vs.turn_rad)}};
      // Object classes in this state (objects only): see -> visible/occluded, reach -> any hand.
      const auto& list = vs.spec->ability == Ability::kSee ? ap.see_states : ap.reach_states;
      const std::size_t k =
          static_cast<std::size_t>(std::find(list.begin(), list.end(), static_cast<int>(si)) - list.begin());
      nlohmann::json good = nlohmann::json::array(), blocked = nlohmann::json::array();
      for (EntityId o : engine.objects()) {
        if (vs.spec->ability == Ability::kSee) {
          const SeeStatus st = ap.see[k].objects[o.value()].status;
          if (st == SeeStatus::kVisible) good.push_back(scene.entity(o).name);
          if (st == SeeStatus::kOccluded) blocked.push_back(scene.entity(o).name);
        } else {
          bool r = false, b = false;
          for (const auto& hand : ap.reach[k].objects) {
            r = r || hand[o.value()].status == ReachStatus::kReachable;
            b = b || hand[o.value()].status == ReachStatus::kObstructed;
          }
          if (r)
            good.push_back(scene.entity(o).name);
          else if (b)
            blocked.push_back(scene.entity(o).name);
        }
      }
      js[vs.spec->ability == Ability::kSee ? "visible" : "reachable"] = good;
      js[vs.spec->ability == Ability::kSee ? "occluded" : "obstructed"] = blocked;
      ja["states"].push_back(js);
    }
    nlohmann::json maps;
    for (int L = 0; L < kMapLevels; ++L) {
      maps["see"][h.name(Ability::kSee, static_cast<Effort>(L))] = ap.see_maps[static_cast<std::size_t>(L)].count();
      for (std::size_t hd = 0; hd < ap.reach_maps[static_cast<std::size_t>(L)].size(); ++hd)
        maps["reach"][agent.model->semantics.arms[hd].side][h.name(Ability::kReach, static_cast<Effort>(L))] =
            ap.reach_maps[static_cast<std::size_t>(L)][hd].count();
    }
    ja["maps"] = maps;
    ja["objects"] = nlohmann::json::array();
    for (EntityId o : engine.objects()) {
      const LeastEffort se = req.displacement ? engine.leastEffortWithDisplacement(ap.agent, o, Ability::kSee)
                                              : engine.leastEffort(ap.agent, o, Ability::kSee);
      const LeastEffort re = req.displacement ? engine.leastEffortWithDisplacement(ap.agent, o, Ability::kReach)
                                              : engine.leastEffort(ap.agent, o, Ability::kReach);
      nlohmann::json jo;
      jo["id"] = scene.entity(o).name;
      jo["see"] = {{"effort", h.name(Ability::kSee, se.effort)},
                   {"actions", se.actions},
                   {"state", se.state},
                   {"score", se.score},
                   {"occluders", names(scene, se.blockers)}};
      jo["reach"] = {
          {"effort", h.name(Ability::kReach, re.effort)},
          {"hand", re.hand >= 0 ? nlohmann::json(agent.model->semantics.arms[static_cast<std::size_t>(re.hand)].side)
                                : nlohmann::json(nullptr)},
          {"hands", nlohmann::json::array()},
          {"actions", re.actions},
          {"state", re.state},
          {"obstructors", names(scene, re.blockers)}};
      for (int hi : re.hands)
        jo["reach"]["hands"].push_back(agent.model->semantics.arms[static_cast<std::size_t>(hi)].side);
      for (auto* le : {&se, &re})
        if (le->displaced_base) {
          const Vec3 p = le->displaced_base->translation();
          jo[le == &se ? "see" : "reach"]["position"] = {p.x(), p.y()};
        }
      ja["objects"].push_back(jo);
    }
    j["agents"].push_back(ja);
  }
  j["graph"] = nlohmann::json::array();
  for (const AbilityEdge& e : engine.abilityGraph()) {
    if (req.agent && *req.agent != e.agent) continue;
    j["graph"].push_back({{"agent", scene.agent(e.agent).name},
                          {"object", scene.entity(e.object).name},
                          {"see", h.name(Ability::kSee, e.see)},
                          {"reach", h.name(Ability::kReach, e.reach)}});
  }
  const PerspectiveTiming& t = engine.timing();
  j["timing_ms"] = {{"grid", t.grid_ms}, {"states", t.states_ms}, {"maps", t.maps_ms}, {"total", t.total_ms}};
  return j;
}

std::vector<std::filesystem::path> exportPly(const PerspectiveEngine& engine, const std::filesystem::path& dir,
                                             std::optional<AgentId> agent) {
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> files;
  const WorkspaceGrid& g = engine.grid();
  const auto write = [&](const std::string& name, const Bitset& b) {
    std::string s = fmt::format(
        "ply\nformat ascii 1.0\ncomment manava Mightability Map {}\nelement vertex {}\n"
        "property float x\nproperty float y\nproperty float z\nend_header\n",
        name, b.count());
    b.forEach([&](std::size_t c) {
      const Vec3 p = g.center(c);
      s += fmt::format("{:.4f} {:.4f} {:.4f}\n", p.x(), p.y(), p.z());
    });
    const auto path = dir / (name + ".ply");
    writeFileAtomic(path, s);
    files.push_back(path);
  };
  const EffortHierarchy& h = engine.hierarchy();
  for (const AgentPerspective& ap : engine.agents()) {
    if (agent && *agent != ap.agent) continue;
    const world::Agent& a = engine.scene().agent(ap.agent);
    for (int L = 0; L < kMapLevels; ++L) {
      write(fmt::format("{}_see_{}", a.name, h.name(Ability::kSee, static_cast<Effort>(L))),
            ap.see_maps[static_cast<std::size_t>(L)]);
      for (std::size_t hd = 0; hd < ap.reach_maps[static_cast<std::size_t>(L)].size(); ++hd)
        write(fmt::format("{}_reach_{}_{}", a.name, a.model->semantics.arms[hd].side,
                          h.name(Ability::kReach, static_cast<Effort>(L))),
              ap.reach_maps[static_cast<std::size_t>(L)][hd]);
    }
  }
  write("support_cells", g.supportCells());
  return files;
}

}  // namespace manava::perspective
