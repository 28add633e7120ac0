// Re-shapes the libraries' results into the view document (docs/viewer.md). Numbers are rounded
// to what a picture needs (0.1 mm, 1 ms) so a 200k-cell map and a 90 s run stay a few MB.
#include "manava/viewer/view_data.h"

#include <cmath>
#include <map>

#include "manava/core/error.h"
#include "manava/core/file_io.h"
#include "manava/perspective/report.h"
#include "manava/world/scene_report.h"

namespace manava::viewer {
namespace {

double round4(double x) { return std::round(x * 1e4) / 1e4; }

nlohmann::json vec(const Vec3& v) { return {round4(v.x()), round4(v.y()), round4(v.z())}; }

nlohmann::json shapeJson(const world::Shape& shape, std::map<const world::TriMesh*, int>& mesh_index,
                         nlohmann::json& meshes) {
  if (const auto* b = std::get_if<world::Box>(&shape)) return {{"type", "box"}, {"size", vec(b->size)}};
  if (const auto* c = std::get_if<world::Cylinder>(&shape))
    return {{"type", "cylinder"}, {"radius", round4(c->radius)}, {"height", round4(c->height)}};
  if (const auto* s = std::get_if<world::Sphere>(&shape)) return {{"type", "sphere"}, {"radius", round4(s->radius)}};
  const auto& m = std::get<world::MeshShape>(shape);
  auto [it, fresh] = mesh_index.try_emplace(m.mesh.get(), static_cast<int>(meshes.size()));
  if (fresh) {
    nlohmann::json v = nlohmann::json::array();
    nlohmann::json t = nlohmann::json::array();
    for (const auto& p : m.mesh->vertices)
      for (int k = 0; k < 3; ++k) v.push_back(round4(p[k]));
    for (const auto& tri : m.mesh->triangles)
      for (int k = 0; k < 3; ++k) t.push_back(tri[k]);
    meshes.push_back({{"source", m.source}, {"vertices", std::move(v)}, {"triangles", std::move(t)}});
  }
  return {{"type", "mesh"}, {"mesh", it->second}};
}

/// Every cell of `maps[3]` with the lowest level whose cumulative map holds it.
template <class MapAt>
nlohmann::json cloud(MapAt map_at) {
  std::vector<std::uint32_t> cells;
  std::vector<std::uint8_t> levels;
  map_at(perspective::kMapLevels - 1).forEach([&](std::size_t i) {
    int level = 0;
    while (level < perspective::kMapLevels - 1 && !map_at(level).test(i)) ++level;
    cells.push_back(static_cast<std::uint32_t>(i));
    levels.push_back(static_cast<std::uint8_t>(level));
  });
  return {{"cells", cells}, {"level", levels}};
}

nlohmann::json indices(const Bitset& b) {
  std::vector<std::uint32_t> out;
  b.forEach([&](std::size_t i) { out.push_back(static_cast<std::uint32_t>(i)); });
  return out;
}

}  // namespace

nlohmann::json sceneView(const world::Scene& scene) {
  nlohmann::json j = world::sceneToJson(scene);
  nlohmann::json bodies = nlohmann::json::array();
  nlohmann::json meshes = nlohmann::json::array();
  std::map<const world::TriMesh*, int> mesh_index;
  for (const world::Body& b : scene.bodies()) {
    const world::Entity& e = scene.entity(b.entity);
    const Quat q(b.X_WG.rotation());
    nlohmann::json body{{"entity", e.name},
                        {"kind", world::entityKindName(e.kind)},
                        {"shape", shapeJson(*b.shape, mesh_index, meshes)},
                        {"p", vec(b.X_WG.translation())},
                        {"q", {round4(q.x()), round4(q.y()), round4(q.z()), round4(q.w())}}};
    if (b.link >= 0 && e.kind == world::EntityKind::Agent)
      body["link"] = scene.agentOf(b.entity).model->kinematics.links.at(static_cast<std::size_t>(b.link)).name;
    bodies.push_back(std::move(body));
  }
  j["bodies"] = std::move(bodies);
  j["meshes"] = std::move(meshes);
  return j;
}

nlohmann::json perspectiveView(const perspective::PerspectiveEngine& engine) {
  using perspective::Ability;
  nlohmann::json j = perspective::perspectiveJson(engine);
  j.erase("graph");
  for (auto& a : j["agents"]) a.erase("states");  // per-state object lists: large, not drawn
  const auto& grid = engine.grid();
  const auto dims = grid.dims();
  j["grid"]["min"] = vec(grid.workspace().min);
  j["grid"]["cell"] = grid.cell();
  j["grid"]["dims"] = {dims[0], dims[1], dims[2]};
  j["support_cells"] = indices(grid.supportCells());
  j["open_side_cells"] = indices(grid.openSideCells());
  nlohmann::json levels = nlohmann::json::array();
  for (int l = 0; l < perspective::kMapLevels; ++l) {
    levels.push_back({{"see", engine.hierarchy().name(Ability::kSee, static_cast<perspective::Effort>(l))},
                      {"reach", engine.hierarchy().name(Ability::kReach, static_cast<perspective::Effort>(l))}});
  }
  j["levels"] = std::move(levels);
  for (const auto& ap : engine.agents()) {
    const world::Agent& agent = engine.scene().agent(ap.agent);
    nlohmann::json& out = j["agents"][ap.agent.value()];
    out["clouds"]["see"] = cloud([&](int l) -> const Bitset& { return ap.see_maps[static_cast<std::size_t>(l)]; });
    const auto& arms = agent.model->semantics.arms;
    for (std::size_t h = 0; h < arms.size(); ++h) {
      out["clouds"]["reach"][arms[h].side] =
          cloud([&](int l) -> const Bitset& { return ap.reach_maps[static_cast<std::size_t>(l)][h]; });
    }
  }
  return j;
}

nlohmann::json mapView(const navigation::OccupancyGrid& map, const navigation::Structure& structure) {
  std::string cells(map.size(), '0');
  for (std::size_t i = 0; i < map.size(); ++i)
    cells[i] = static_cast<char>('0' + static_cast<int>(map.at(static_cast<int>(i))));
  std::vector<std::uint32_t> voronoi;
  for (std::size_t i = 0; i < structure.voronoi.size(); ++i)
    if (structure.voronoi[i]) voronoi.push_back(static_cast<std::uint32_t>(i));
  nlohmann::json ibls = nlohmann::json::array();
  for (const auto& b : structure.ibls) {
    ibls.push_back({{"p1", {round4(b.p1_M.x()), round4(b.p1_M.y())}},
                    {"p2", {round4(b.p2_M.x()), round4(b.p2_M.y())}},
                    {"kind", navigation::toString(b.kind)}});
  }
  return {{"name", map.name},
          {"width", map.width()},
          {"height", map.height()},
          {"resolution", map.resolution()},
          {"origin", {map.origin().x(), map.origin().y()}},
          {"cells", std::move(cells)},
          {"voronoi", std::move(voronoi)},
          {"ibls", std::move(ibls)}};
}

nlohmann::json runView(const std::string& label, const std::string& kind, const navigation::SimResult& sim,
                       const std::string& map_key) {
  auto samples = [](const std::vector<navigation::TrajectorySample>& s) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& x : s)
      out.push_back({round4(x.t_s), round4(x.p_M.x()), round4(x.p_M.y()), round4(x.heading_rad), x.active ? 1 : 0});
    return out;
  };
  nlohmann::json people = nlohmann::json::array();
  for (std::size_t i = 0; i < sim.people.size(); ++i) {
    people.push_back({{"id", i < sim.person_ids.size() ? sim.person_ids[i] : static_cast<int>(i)},
                      {"radius", i < sim.person_radii.size() ? sim.person_radii[i] : 0.25},
                      {"samples", samples(sim.people[i])}});
  }
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : sim.events) {
    events.push_back({{"t", round4(e.t_s)},
                      {"type", e.type},
                      {"reason", e.reason},
                      {"person", e.person},
                      {"side", e.side},
                      {"distance_m", round4(e.distance_m)}});
  }
  nlohmann::json path = nlohmann::json::array();
  for (const auto& p : sim.last_path_M) path.push_back({round4(p.x()), round4(p.y())});
  return {{"label", label},
          {"kind", kind},
          {"success", sim.success},
          {"map", map_key},
          {"robot", samples(sim.robot)},
          {"people", people},
          {"events", events},
          {"path", path}};
}

nlohmann::json regionsView(const navigation::ProximityParams& proximity) {
  auto shape = [](const navigation::RegionShape& r) {
    return nlohmann::json{{"front", r.front_m}, {"back", r.back_m}, {"left", r.left_m}, {"right", r.right_m}};
  };
  return {{"intimate", shape(proximity.intimate)},
          {"personal", shape(proximity.personal)},
          {"social", shape(proximity.social)}};
}

namespace {

double num(const nlohmann::json& o, const char* key, double fallback = 0.0) {
  const auto it = o.find(key);
  return it != o.end() && it->is_number() ? it->get<double>() : fallback;
}

/// [[t, x, y, heading, active]] from [{t, x, y, heading?, active?}]; heading from the motion when absent.
nlohmann::json samplesFromObjects(const nlohmann::json& list) {
  nlohmann::json out = nlohmann::json::array();
  double heading = 0.0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& s = list[i];
    if (s.contains("heading")) {
      heading = num(s, "heading");
    } else if (i + 1 < list.size()) {
      const double dx = num(list[i + 1], "x") - num(s, "x");
      const double dy = num(list[i + 1], "y") - num(s, "y");
      if (dx * dx + dy * dy > 1e-10) heading = std::atan2(dy, dx);
    }
    const bool active = !s.contains("active") || s["active"].get<bool>();
    out.push_back({num(s, "t"), num(s, "x"), num(s, "y"), round4(heading), active ? 1 : 0});
  }
  return out;
}

}  // namespace

nlohmann::json runViewFromJson(const nlohmann::json& run, const std::string& source, const std::string& map_key) {
  nlohmann::json v{{"label", source},
                   {"map", map_key},
                   {"events", run.value("events", nlohmann::json::array())},
                   {"metrics", run.value("metrics", nlohmann::json::object())}};
  v["people"] = nlohmann::json::array();
  const bool is_guide = run.contains("robot") && run.contains("person_trajectory");
  if (is_guide) {
    v["kind"] = "guide";
    v["planner"] = run.value("controller", "guide");
    v["robot"] = samplesFromObjects(run["robot"]);
    v["people"].push_back({{"id", 0}, {"radius", 0.25}, {"samples", samplesFromObjects(run["person_trajectory"])}});
    v["states"] = run.value("states", nlohmann::json::array());
    v["path"] = nlohmann::json::array();
    for (const auto& p : run.value("route", nlohmann::json::array())) v["path"].push_back(p);
  } else if (run.contains("path") && run["path"].is_array()) {
    v["kind"] = "navigation";
    v["planner"] = run.value("planner", "");
    v["robot"] = samplesFromObjects(run["path"]);
    for (const auto& p : run.value("people", nlohmann::json::array())) {
      v["people"].push_back({{"id", p.value("id", 0)},
                             {"radius", p.value("radius", 0.25)},
                             {"samples", samplesFromObjects(p.value("samples", nlohmann::json::array()))}});
    }
    v["path"] = nlohmann::json::array();
  } else {
    throw InputError(InputIssue{{source, 0, 0},
                                "(document)",
                                "the JSON of `manava navigate --json` (path) or `manava guide --json` (robot, "
                                "person_trajectory)",
                                "neither"});
  }
  return v;
}

namespace {

const nlohmann::json* firstOf(const nlohmann::json& o, std::initializer_list<const char*> keys) {
  for (const char* k : keys)
    if (o.is_object() && o.contains(k)) return &o[k];
  return nullptr;
}

/// One trajectory posed frame by frame, or a reason why not.
std::string poseTrajectory(world::Scene& scene, const nlohmann::json& t, nlohmann::json& out) {
  const auto* agent = firstOf(t, {"agent", "robot"});
  const auto* names = firstOf(t, {"joint_names", "joints"});
  const auto* points = firstOf(t, {"waypoints", "points"});
  if (!agent || !agent->is_string()) return "no agent/robot id";
  const auto id = scene.findAgent(agent->get<std::string>());
  if (!id) return "agent '" + agent->get<std::string>() + "' is not in the scene";
  if (!names || !names->is_array() || !points || !points->is_array()) return "no joint_names and waypoints";
  const world::Entity& entity = scene.entity(scene.agent(*id).entity);
  out["agent"] = entity.name;
  out["times"] = nlohmann::json::array();
  out["frames"] = nlohmann::json::array();
  for (const auto& w : *points) {
    const auto* q = firstOf(w, {"q", "positions"});
    const auto* t_s = firstOf(w, {"t", "time", "time_from_start"});
    if (!q || !q->is_array() || q->size() != names->size()) return "a waypoint's q does not match joint_names";
    for (std::size_t j = 0; j < names->size(); ++j) {
      if (!(*q)[j].is_number()) return "a joint value is not a number";
      if (!scene.setAgentJoint(*id, (*names)[j].get<std::string>(), (*q)[j].get<double>()))
        return "joint '" + (*names)[j].get<std::string>() + "' is not a movable joint of " + entity.name;
    }
    nlohmann::json frame = nlohmann::json::array();
    const auto [first, count] = scene.bodyRange(scene.agent(*id).entity);
    for (std::size_t b = first; b < first + count; ++b) {
      const world::Body& body = scene.bodies()[b];
      const Quat r(body.X_WG.rotation());
      frame.push_back({{"entity", entity.name},
                       {"link", scene.agent(*id).model->kinematics.links.at(static_cast<std::size_t>(body.link)).name},
                       {"p", vec(body.X_WG.translation())},
                       {"q", {round4(r.x()), round4(r.y()), round4(r.z()), round4(r.w())}}});
    }
    out["times"].push_back(t_s && t_s->is_number() ? t_s->get<double>() : static_cast<double>(out["times"].size()));
    out["frames"].push_back(std::move(frame));
  }
  return "";
}

}  // namespace

nlohmann::json planView(world::Scene& scene, const nlohmann::json& plan) {
  nlohmann::json v{{"trajectories", nlohmann::json::array()}, {"skipped", nlohmann::json::array()}};
  const auto* list = firstOf(plan, {"trajectories"});
  if (!list || !list->is_array()) return v;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const auto& t = (*list)[i];
    const std::string name = t.is_object() && t.contains("name") && t["name"].is_string()
                                 ? t["name"].get<std::string>()
                                 : "trajectory " + std::to_string(i);
    nlohmann::json posed{{"name", name}};
    const std::string why = poseTrajectory(scene, t, posed);
    if (why.empty()) {
      v["trajectories"].push_back(std::move(posed));
    } else {
      v["skipped"].push_back({{"name", name}, {"reason", why}});
    }
  }
  return v;
}

nlohmann::json readJsonFile(const std::filesystem::path& file) {
  const std::string text = readTextFile(file);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(InputIssue{
        {file.string(), 0, 0}, "(document)", "a JSON document", "a parse error at byte " + std::to_string(e.byte)});
  }
}

}  // namespace manava::viewer
