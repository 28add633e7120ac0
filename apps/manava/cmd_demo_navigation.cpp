// `manava demo` section "navigation": the social robot and the purely reactive robot on two of the
// scripted scenarios (a person met head-on in a corridor, a group of three), with the social
// metrics of each run and an SVG of the social run beside the report.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "demo_registry.h"
#include "manava/core/file_io.h"
#include "manava/navigation/scenarios.h"
#include "manava/navigation/svg.h"
#ifdef MANAVA_HAS_VIEWER
#include "manava/viewer/view_data.h"
#endif

namespace manava::cli {
namespace {

DemoSection navigationSection(const DemoContext& ctx) {
  using namespace manava::navigation;
  const RuleSet rules = defaultRuleSet();
  DemoSection s;
  s.title = "Navigation: social robot vs purely reactive robot (thesis §6.2)";
  s.json["runs"] = nlohmann::json::array();
  s.text = fmt::format("{:<18} {:<9} {:>7} {:>10} {:>9} {:>11} {:>10} {:>8}\n", "scenario", "planner", "success",
                       "collisions", "passes ok", "min dist m", "discomfort", "path/sp");
  for (const std::string name : {"corridor_head_on", "group_of_three"}) {
    const auto scenario = scriptedScenario(name);
    if (!scenario) continue;
    for (const PlannerKind kind : {PlannerKind::kSocial, PlannerKind::kReactive}) {
      const ScenarioRun run = runScenario(*scenario, kind, rules, 1);
      const Metrics& m = run.metrics;
      s.text += fmt::format("{:<18} {:<9} {:>7} {:>10} {:>6}/{:<2} {:>11.2f} {:>10.0f} {:>8.2f}\n", name,
                            toString(kind), m.success ? "yes" : "no", m.collisions, m.correct_side_passes, m.passes,
                            m.min_person_distance_m.value_or(0.0), m.weighted_discomfort, m.path_ratio.value_or(0.0));
      nlohmann::json j{{"scenario", name},
                       {"planner", toString(kind)},
                       {"success", m.success},
                       {"reached", m.reached},
                       {"collisions", m.collisions},
                       {"passes", m.passes},
                       {"correct_side_passes", m.correct_side_passes},
                       {"min_person_distance_m",
                        m.min_person_distance_m ? nlohmann::json(*m.min_person_distance_m) : nlohmann::json(nullptr)},
                       {"weighted_discomfort", m.weighted_discomfort},
                       {"path_ratio", m.path_ratio ? nlohmann::json(*m.path_ratio) : nlohmann::json(nullptr)}};
      if (kind == PlannerKind::kSocial) {
        const std::string svg = "navigation_" + name + ".svg";
        writeFileAtomic(ctx.out_dir / svg,
                        renderSvg(scenario->map, run.structure, rules, &run.sim, run.sim.last_path_M));
        j["svg"] = svg;
      }
#ifdef MANAVA_HAS_VIEWER
      if (!s.view["maps"].contains(name)) s.view["maps"][name] = viewer::mapView(scenario->map, run.structure);
      nlohmann::json v = viewer::runView(name + " — " + toString(kind), "navigation", run.sim, name);
      v["planner"] = toString(kind);
      v["regions"] = viewer::regionsView(rules.proximity);
      v["metrics"] = j;
      s.view["runs"].push_back(std::move(v));
#endif
      s.json["runs"].push_back(std::move(j));
    }
  }
  return s;
}
MANAVA_DEMO_SECTION("navigation", 50, navigationSection);

}  // namespace
}  // namespace manava::cli
