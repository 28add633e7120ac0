// `manava demo` section "guide": the social robot guide with a person who leaves toward another
// place and one who disappears behind a corner, on the real LAAS map when ../shared/data is
// present, else on the bundled synthetic hall. Writes guide_*.svg beside the report.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "demo_registry.h"
#include "manava/core/file_io.h"
#include "manava/guide/guide_run.h"
#ifdef MANAVA_HAS_VIEWER
#include "manava/navigation/structure.h"
#include "manava/viewer/view_data.h"
#endif

namespace manava::cli {
namespace {

DemoSection guideSection(const DemoContext& ctx) {
  const guide::GuideParams params = guide::defaultGuideParams();
  const navigation::RuleSet rules = navigation::defaultRuleSet();
  DemoSection s;
  s.title = "Guide: tolerant guiding and goal-oriented re-engagement (thesis §6.4)";
  std::string text;
  s.json["runs"] = nlohmann::json::array();
  for (const std::string person : {"side_switch", "leave", "disappear"}) {
    auto sc = guide::realMapScenario(sharedDataDir(), person);
    const bool real = sc.has_value();
    if (!sc) sc = guide::syntheticHallScenario(person);
    const guide::GuideRun run = guide::runGuide(*sc, guide::ControllerKind::kGuide, 1, params, rules);
    const std::string svg = "guide_" + person + ".svg";
    writeFileAtomic(ctx.out_dir / svg, guide::guideRunSvg(run, sc->map));
    const auto& m = run.metrics;
    text += fmt::format(
        "{} on {} map: goal with person {}, deviations {} (unnecessary {}), time {:.1f} s (direct {:.1f} s)\n", person,
        real ? "LAAS (real)" : "synthetic hall", m.goal_reached ? "yes" : "no", m.deviations, m.unnecessary_deviations,
        m.total_time_s, m.direct_time_s);
    std::string seq;
    for (const auto& st : run.states) seq += fmt::format(" {}@{:.1f}", guide::toString(st.state), st.t_s);
    text += "  states:" + seq + "\n";
    nlohmann::json j = nlohmann::json::parse(guide::guideRunJson(run, false));
    s.json["runs"].push_back({{"person", person},
                              {"map", real ? "laas" : "synthetic_hall"},
                              {"svg", svg},
                              {"states", j["states"]},
                              {"metrics", j["metrics"]}});
#ifdef MANAVA_HAS_VIEWER
    const std::string map_key = real ? "laas" : "synthetic_hall";
    if (!s.view["maps"].contains(map_key))
      s.view["maps"][map_key] = viewer::mapView(sc->map, navigation::buildStructure(sc->map));
    nlohmann::json v = viewer::runView("guide — " + person, "guide", run.sim, map_key);
    v["planner"] = "guide";
    v["regions"] = viewer::regionsView(rules.proximity);
    v["states"] = j["states"];
    v["metrics"] = j["metrics"];
    v["path"] = nlohmann::json::array();
    for (const Vec2& q : run.route_M) v["path"].push_back({q.x(), q.y()});
    s.view["runs"].push_back(std::move(v));
#endif
  }
  s.text = text;
  return s;
}

}  // namespace
}  // namespace manava::cli

MANAVA_DEMO_SECTION("guide", 60, manava::cli::guideSection);
