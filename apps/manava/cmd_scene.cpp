// `manava scene check FILE` and `manava scene show FILE [--json]`.
#include <cstdio>

#include "cli_json.h"
#include "command.h"
#include "manava/world/scene_loader.h"
#include "manava/world/scene_report.h"

namespace manava::cli {
namespace {

Runner setupScene(CLI::App& sub) {
  sub.require_subcommand(1);
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto mode = std::make_shared<std::string>();

  CLI::App* check = sub.add_subcommand("check", "Validate a scene file and summarise it (exit 2 on bad input)");
  check->add_option("FILE", *file, "scene YAML")->required();
  check->footer("Example: manava scene check data/scenes/table-two-humans-pr2.yaml --json");
  check->add_flag("--json", *json, "print the summary as JSON");
  check->callback([mode] { *mode = "check"; });

  CLI::App* show = sub.add_subcommand("show", "Print entities with resolved poses, bounds and agent frames");
  show->add_option("FILE", *file, "scene YAML")->required();
  show->footer("Example: manava scene show data/scenes/table-two-humans-pr2.yaml");
  show->add_flag("--json", *json, "JSON output (stable keys, docs/scene-format.md)");
  show->callback([mode] { *mode = "show"; });

  return [file, json, mode]() {
    const world::Scene scene = world::loadScene(*file);
    if (*mode == "check") {
      if (*json) {
        auto j = world::sceneToJson(scene);
        nlohmann::json s = jsonDocument("scene-check");
        s["ok"] = true;
        s["name"] = j["name"];
        s["file"] = *file;
        s["workspace"] = j["workspace"];
        s["entity_count"] = scene.entities().size();
        s["agents"] = nlohmann::json::array();
        for (const auto& a : j["agents"])
          s["agents"].push_back({{"id", a["id"]}, {"dof", a["dof"]}, {"model", a["model"]}});
        tidyNumbers(s);
        std::printf("%s\n", s.dump(2).c_str());
      } else {
        std::printf("ok: %s", world::sceneSummary(scene).c_str());
      }
      return 0;
    }
    if (*json) {
      nlohmann::json j = jsonDocument("scene");
      j.update(world::sceneToJson(scene));
      j["file"] = *file;
      tidyNumbers(j);
      std::printf("%s\n", j.dump(2).c_str());
      return 0;
    }
    std::printf("%s", world::sceneSummary(scene).c_str());
    std::printf("\n%-16s %-10s %-9s %-26s %s\n", "entity", "kind", "shape", "position (m)", "aabb size (m)");
    for (std::size_t i = 0; i < scene.entities().size(); ++i) {
      const auto& e = scene.entities()[i];
      const Aabb b = scene.entityAabb(EntityId(static_cast<EntityId::value_type>(i)));
      const Vec3 p = e.X_WE.translation();
      const Vec3 s = b.size();
      std::printf("%-16s %-10s %-9s (%6.3f, %6.3f, %6.3f)   %.3f x %.3f x %.3f\n", e.name.c_str(),
                  world::entityKindName(e.kind),
                  e.kind == world::EntityKind::Agent ? "links" : world::shapeKind(e.shape), p.x(), p.y(), p.z(), s.x(),
                  s.y(), s.z());
    }
    return 0;
  };
}

MANAVA_COMMAND("scene", "Check or show a scene file", 10, setupScene);

}  // namespace
}  // namespace manava::cli
