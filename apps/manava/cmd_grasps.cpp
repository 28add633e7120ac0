// `manava grasps SCENE --object ID --hand pr2|jido|human [--json] [--cache DIR]`: the object
// property database entry of one scene object for one hand (grasps ranked by quality, stable
// placements by stability), computed once and cached on disk. Keys: docs/affordance.md.
#include <cstdio>

#include "command.h"
#include "manava/affordance/report.h"
#include "manava/core/file_checks.h"
#include "manava/core/file_io.h"
#include "manava/world/scene_loader.h"

namespace manava::cli {
namespace {

Runner setupGrasps(CLI::App& sub) {
  auto file = std::make_shared<std::string>();
  auto object = std::make_shared<std::string>();
  auto hand = std::make_shared<std::string>();
  auto cache = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  sub.add_option("SCENE", *file, "scene YAML")->required();
  sub.add_option("--object", *object, "object id")->required();
  sub.add_option("--hand", *hand, "pr2, jido or human")->required();
  sub.add_option("--cache", *cache, "cache directory (default: $MANAVA_CACHE_DIR or <build>/cache/objects)");
  sub.add_flag("--json", *json, "JSON output (docs/affordance.md)");
  return [=]() {
    // A cache named on the command line is checked before the grasps are computed (the default
    // one is created as needed).
    if (!cache->empty()) checkOutputDir(*cache, "--cache");
    const world::Scene scene = world::loadScene(*file);
    const auto id = scene.findEntity(*object);
    if (!id || scene.entity(*id).kind == world::EntityKind::Agent)
      throw InputError(
          InputIssue{{*file, 0, 0}, "--object", "an object or furniture id of the scene", "'" + *object + "'"});
    const world::Entity& e = scene.entity(*id);
    if (const auto* m = std::get_if<world::MeshShape>(&e.shape); m && (!m->mesh || m->mesh->triangles.empty()))
      throw InputError(InputIssue{e.where, "--object", "an object with a mesh (triangles) to grasp",
                                  "'" + *object + "' without one"});
    bool known = false;
    for (const auto& n : affordance::handNames()) known |= n == *hand;
    if (!known) throw InputError(InputIssue{{*file, 0, 0}, "--hand", "pr2, jido or human", "'" + *hand + "'"});
    affordance::ObjectDatabase db(cache->empty() ? affordance::defaultCacheDir() : std::filesystem::path(*cache),
                                  dataDir(), affordance::loadGraspParams(dataDir() / "affordance" / "grasps.yaml"));
    const auto& props = db.get(e.shape, *hand, scene.name + "." + e.name);
    const nlohmann::json j = affordance::propertiesJson(props, e.name);
    if (*json) {
      std::printf("%s\n", j.dump(2).c_str());
      return 0;
    }
    std::printf("%s / %s: %zu grasps, %zu stable placements (%s, %.1f ms)\n", e.name.c_str(), hand->c_str(),
                props.grasps.size(), props.placements.size(), props.cache.c_str(), props.build_ms);
    std::printf("  %-10s %-26s %-22s %8s %8s\n", "type", "centre (m, object frame)", "approach", "opening", "quality");
    for (const auto& g : props.grasps) {
      const Vec3 c = g.X_OG.translation(), a = g.X_OG.linear().col(0);
      std::printf("  %-10s [%7.3f %7.3f %7.3f]  [%6.2f %6.2f %6.2f] %8.3f %8.3f\n", affordance::graspTypeName(g.type),
                  c.x(), c.y(), c.z(), a.x(), a.y(), a.z(), g.opening, g.quality);
    }
    std::printf("  placements (facet normal, stability m):\n");
    for (const auto& p : props.placements)
      std::printf("  [%6.2f %6.2f %6.2f] %.4f\n", p.normal_O.x(), p.normal_O.y(), p.normal_O.z(), p.stability);
    return 0;
  };
}

}  // namespace
}  // namespace manava::cli

MANAVA_COMMAND("grasps", "Object property database: grasps and stable placements of an object for a hand", 31,
               manava::cli::setupGrasps);
