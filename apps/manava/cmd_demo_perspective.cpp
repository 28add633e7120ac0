// `manava demo` section "perspective": each agent's least efforts for every object of the scene.
#include <fmt/format.h>

#include "demo_registry.h"
#include "manava/perspective/perspective_engine.h"
#include "manava/perspective/report.h"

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
  return s;
}

}  // namespace
}  // namespace manava::cli

MANAVA_DEMO_SECTION("perspective", 20, manava::cli::perspectiveSection);
