// `manava perspective SCENE [--agent ID] [--params FILE] [--json] [--export DIR] [--stream STATES.jsonl]`:
// Mightability Analysis of a scene (least efforts per agent and object, map sizes, timings, the
// parameters used), or a replay of a world-state stream through the incremental update.
// Keys: docs/perspective.md.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <tuple>

#include "cli_json.h"
#include "command.h"
#include "manava/core/deadline.h"
#include "manava/core/file_checks.h"
#include "manava/core/file_io.h"
#include "manava/perspective/perspective_engine.h"
#include "manava/perspective/report.h"
#include "manava/world/scene_loader.h"
#include "manava/world/world_stream.h"

namespace manava::cli {
namespace {

/// What changed in a frame, for update(): an agent whose only changes are neck joints turned its
/// head; any other agent change moves the agent; everything else moved as an entity.
perspective::SceneChange changeOf(const world::Scene& scene, const world::WorldFrame& f,
                                  const std::vector<EntityId>& changed) {
  perspective::SceneChange ch;
  for (EntityId e : changed) {
    const world::Entity& ent = scene.entity(e);
    if (ent.kind != world::EntityKind::Agent) {
      ch.moved_entities.push_back(e);
      continue;
    }
    const AgentId a = ent.agent;
    const auto& sem = scene.agent(a).model->semantics;
    const auto& kin = scene.agent(a).model->kinematics;
    bool neck_only = !f.poses.count(ent.name) && f.joints.count(ent.name);
    if (neck_only)
      for (const auto& [joint, v] : f.joints.at(ent.name)) {
        const int j = kin.jointIndex(joint);
        neck_only = neck_only && j >= 0 && (j == sem.neck_pan || j == sem.neck_tilt);
      }
    (neck_only ? ch.head_turned : ch.moved_agents).push_back(a);
  }
  return ch;
}

/// Replays `stream` through update(): per frame what changed and the least efforts gained
/// (lower effort now) and lost (higher), with the update time.
int replayStream(world::Scene& scene, const std::string& stream, bool json, bool no_timings) {
  const std::vector<world::WorldFrame> frames = world::loadWorldStream(stream);
  perspective::PerspectiveEngine engine(scene);
  engine.computeAll();
  const auto& h = engine.hierarchy();
  const auto objects = engine.objects();
  using Key = std::tuple<std::size_t, std::size_t, int>;
  const auto snapshot = [&] {
    std::map<Key, perspective::Effort> m;
    for (const auto& ap : engine.agents())
      for (EntityId o : objects)
        for (int ab = 0; ab < 2; ++ab)
          m[{ap.agent.value(), o.value(), ab}] = engine.leastEffort(ap.agent, o, perspective::Ability(ab)).effort;
    return m;
  };
  auto before = snapshot();
  nlohmann::json out;
  out["scene"] = scene.name;
  out["stream"] = std::filesystem::path(stream).filename().string();
  out["initial_ms"] = engine.timing().maps_ms;
  out["frames"] = nlohmann::json::array();
  if (!json)
    std::printf("%s: %zu frames, initial computation %.1f ms\n", scene.name.c_str(), frames.size(),
                engine.timing().maps_ms);
  for (const world::WorldFrame& f : frames) {
    const std::vector<EntityId> changed = world::applyFrame(scene, f, stream);
    Stopwatch sw;
    engine.update(changeOf(scene, f, changed));
    const double ms = sw.elapsedMs();
    const auto after = snapshot();
    nlohmann::json jf{{"t", f.t}, {"line", f.line}, {"update_ms", ms}};
    jf["changed"] = nlohmann::json::array();
    for (EntityId e : changed) jf["changed"].push_back(scene.entity(e).name);
    jf["gained"] = nlohmann::json::array();
    jf["lost"] = nlohmann::json::array();
    for (const auto& [k, to] : after) {
      const perspective::Effort from = before.at(k);
      if (from == to) continue;
      const auto ab = perspective::Ability(std::get<2>(k));
      jf[to < from ? "gained" : "lost"].push_back({{"agent", scene.agents()[std::get<0>(k)].name},
                                                   {"object", scene.entities()[std::get<1>(k)].name},
                                                   {"ability", perspective::abilityName(ab)},
                                                   {"from", h.name(ab, from)},
                                                   {"to", h.name(ab, to)}});
    }
    if (!json) {
      std::printf("t %7.2f  %6.2f ms  %zu changed, %zu gained, %zu lost\n", f.t, ms, changed.size(),
                  jf["gained"].size(), jf["lost"].size());
      for (const char* kind : {"gained", "lost"})
        for (const auto& c : jf[kind])
          std::printf("    %-6s %s %s %s: %s -> %s\n", kind, c["agent"].get<std::string>().c_str(),
                      c["ability"].get<std::string>().c_str(), c["object"].get<std::string>().c_str(),
                      c["from"].get<std::string>().c_str(), c["to"].get<std::string>().c_str());
    }
    out["frames"].push_back(std::move(jf));
    before = after;
  }
  if (json) std::printf("%s\n", finishJsonDocument(std::move(out), "perspective-stream", no_timings).c_str());
  return 0;
}

Runner setupPerspective(CLI::App& sub) {
  auto file = std::make_shared<std::string>();
  auto agent = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto no_timings = std::make_shared<bool>(false);
  auto export_dir = std::make_shared<std::string>();
  auto stream = std::make_shared<std::string>();
  auto params_file = std::make_shared<std::string>();
  sub.add_option("SCENE", *file, "scene YAML")->required();
  sub.add_option("--params", *params_file, "perspective parameters YAML (keys: data/perspective/params.yaml)");
  sub.add_option("--stream", *stream,
                 "replay a world-state stream (JSON Lines) through the incremental update: per frame the least "
                 "efforts gained / lost and the update time");
  sub.add_option("--agent", *agent, "only this agent id");
  sub.add_flag("--json", *json, "JSON output (schema manava.perspective/1; keys: docs/perspective.md)");
  addNoTimingsFlag(sub, *no_timings);
  sub.add_option("--export", *export_dir, "write the Mightability Maps as PLY point clouds into DIR");
  return [=]() {
    if (!export_dir->empty()) checkOutputDir(*export_dir, "--export");
    if (!stream->empty()) {
      world::Scene scene = world::loadScene(*file);
      return replayStream(scene, *stream, *json, *no_timings);
    }
    const world::Scene scene = world::loadScene(*file);
    perspective::ReportRequest req;
    if (!agent->empty()) {
      const auto id = scene.findAgent(*agent);
      if (!id) throw InputError(InputIssue{{*file, 0, 0}, "--agent", "an agent id of the scene", "'" + *agent + "'"});
      req.agent = *id;
    }
    const perspective::PerspectiveParams pp =
        params_file->empty() ? perspective::PerspectiveParams{} : perspective::loadPerspectiveParams(*params_file);
    perspective::PerspectiveEngine engine(scene, pp);
    engine.computeAll();
    nlohmann::json j = perspective::perspectiveJson(engine, req);
    j["params"] = params::toJson(engine.params());
    if (!export_dir->empty()) perspective::exportPly(engine, *export_dir, req.agent);
    if (*json) {
      std::printf("%s\n", finishJsonDocument(j, "perspective", *no_timings).c_str());
      return 0;
    }
    std::printf("%s: grid %d x %d x %d (%zu cells), %.1f ms grid, %.1f ms maps\n", scene.name.c_str(),
                engine.grid().dims()[0], engine.grid().dims()[1], engine.grid().dims()[2], engine.grid().cellCount(),
                engine.timing().grid_ms, engine.timing().maps_ms);
    for (const auto& a : j["agents"]) {
      std::printf("\n%s (%zu states)\n  %-14s %-18s %-40s %-12s %s\n", a["id"].get<std::string>().c_str(),
                  a["states"].size(), "object", "see", "see actions", "reach", "reach actions / hand");
      for (const auto& o : a["objects"]) {
        std::string sa, ra;
        for (const auto& x : o["see"]["actions"]) sa += (sa.empty() ? "" : ",") + x.get<std::string>();
        for (const auto& x : o["reach"]["actions"]) ra += (ra.empty() ? "" : ",") + x.get<std::string>();
        if (!o["reach"]["hand"].is_null()) ra += " (" + o["reach"]["hand"].get<std::string>() + ")";
        std::printf("  %-14s %-18s %-40s %-12s %s\n", o["id"].get<std::string>().c_str(),
                    o["see"]["effort"].get<std::string>().c_str(), sa.c_str(),
                    o["reach"]["effort"].get<std::string>().c_str(), ra.c_str());
      }
    }
    return 0;
  };
}

}  // namespace
}  // namespace manava::cli

MANAVA_COMMAND("perspective", "Mightability Analysis: what each agent might see and reach, with which effort", 20,
               manava::cli::setupPerspective);
