// `manava perspective SCENE [--agent ID] [--json] [--export DIR]`: Mightability Analysis of a scene
// (least efforts per agent and object, map sizes, timings). Keys: docs/perspective.md.
#include <cstdio>

#include "command.h"
#include "manava/core/file_checks.h"
#include "manava/core/file_io.h"
#include "manava/perspective/perspective_engine.h"
#include "manava/perspective/report.h"
#include "manava/world/scene_loader.h"

namespace manava::cli {
namespace {

Runner setupPerspective(CLI::App& sub) {
  auto file = std::make_shared<std::string>();
  auto agent = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto export_dir = std::make_shared<std::string>();
  sub.add_option("SCENE", *file, "scene YAML")->required();
  sub.add_option("--agent", *agent, "only this agent id");
  sub.add_flag("--json", *json, "JSON output (stable keys, docs/perspective.md)");
  sub.add_option("--export", *export_dir, "write the Mightability Maps as PLY point clouds into DIR");
  return [=]() {
    if (!export_dir->empty()) checkOutputDir(*export_dir, "--export");
    const world::Scene scene = world::loadScene(*file);
    perspective::ReportRequest req;
    if (!agent->empty()) {
      const auto id = scene.findAgent(*agent);
      if (!id) throw InputError(InputIssue{{*file, 0, 0}, "--agent", "an agent id of the scene", "'" + *agent + "'"});
      req.agent = *id;
    }
    perspective::PerspectiveEngine engine(scene);
    engine.computeAll();
    const nlohmann::json j = perspective::perspectiveJson(engine, req);
    if (!export_dir->empty()) perspective::exportPly(engine, *export_dir, req.agent);
    if (*json) {
      std::printf("%s\n", j.dump(2).c_str());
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
