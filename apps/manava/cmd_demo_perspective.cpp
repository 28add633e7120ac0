// `manava demo` section "perspective": each agent's least efforts for every object of the scene.
#include <fmt/format.h>

#include "demo_registry.h"
#include "manava/core/file_io.h"
#include "manava/perspective/perspective_engine.h"
#include "manava/perspective/report.h"
#ifdef MANAVA_HAS_VIEWER
#include "manava/viewer/view_data.h"
#include "manava/world/scene_loader.h"
#endif

namespace manava::cli {
namespace {

DemoSection perspectiveSection(const DemoContext& ctx) {
  perspective::PerspectiveEngine engine(ctx.scene);
  engine.computeAll();
  DemoSection s;
  s.title = "Perspective: least feasible efforts (thesis §4.7)";
  s.json = perspective::perspectiveJson(engine);
  std::string t = fmt::format("grid {} cells, maps {:.1f} ms\n", engine.grid().cellCount(), engine.timing().maps_ms);
  for (const auto& a : s.json["agents"]) {
    t += fmt::format("{}:\n", a["id"].get<std::string>());
    for (const auto& o : a["objects"])
      t += fmt::format("  {:<10} see {:<12} reach {:<12} {}\n", o["id"].get<std::string>(),
                       o["see"]["effort"].get<std::string>(), o["reach"]["effort"].get<std::string>(),
                       o["reach"]["hand"].is_null() ? "" : o["reach"]["hand"].get<std::string>());
  }
  s.text = t;
  s.json.erase("graph");
#ifdef MANAVA_HAS_VIEWER
  s.view["perspective"] = viewer::perspectiveView(engine);
  // report.html plots the timings of the thesis's own timing scene (Fig. 4.2, Fig. 4.12 table).
  const world::Scene fig42 = world::loadScene(dataDir() / "scenes/s1-fig4.2-human-hrp2-table.yaml");
  perspective::PerspectiveEngine e42(fig42);
  e42.computeAll();
  s.view["timings"] = {
      {{"name", "3D grid set-up, Fig. 4.2 scene"}, {"ms", e42.timing().grid_ms}, {"thesis_ms", 1600}},
      {{"name", "all Mightability maps, Fig. 4.2 scene"}, {"ms", e42.timing().maps_ms}, {"thesis_ms", 446}},
      {{"name", "grid + maps, this demo's scene"}, {"ms", engine.timing().total_ms}, {"thesis_ms", nullptr}}};
#endif
  return s;
}

}  // namespace
}  // namespace manava::cli

MANAVA_DEMO_SECTION("perspective", 20, manava::cli::perspectiveSection);
