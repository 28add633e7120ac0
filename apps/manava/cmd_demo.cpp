// `manava demo [--out DIR] [--scene FILE]`: runs every registered demo section on the default scene,
// prints them, and writes DIR/demo.json, DIR/report.md and the self-contained DIR/report.html
// (atomically).
#include <algorithm>
#include <cstdio>

#include "cli_json.h"
#include "command.h"
#include "demo_registry.h"
#include "manava/core/file_checks.h"
#include "manava/core/file_io.h"
#include "manava/core/version.h"
#ifdef MANAVA_HAS_VIEWER
#include "manava/viewer/page.h"
#include "manava/viewer/view_data.h"
#endif
#include "manava/world/scene_loader.h"
#include "manava/world/scene_report.h"

namespace manava::cli {

bool registerDemoSection(DemoSectionSpec spec) {
  registry<DemoSectionSpec>().push_back(std::move(spec));
  return true;
}
const std::vector<DemoSectionSpec>& demoSections() { return registry<DemoSectionSpec>(); }

namespace {

DemoSection sceneSection(const DemoContext& ctx) {
  DemoSection s{"Scene", world::sceneSummary(ctx.scene), world::sceneToJson(ctx.scene)};
#ifdef MANAVA_HAS_VIEWER
  s.view["scene"] = viewer::sceneView(ctx.scene);
#endif
  return s;
}

/// Adds one section's part to report.html's view document: runs, maps and timings accumulate.
void mergeView(nlohmann::json& view, nlohmann::json part) {
  for (auto& [key, value] : part.items()) {
    if (key == "runs" || key == "timings") {
      for (auto& x : value) view[key].push_back(std::move(x));
    } else if (key == "maps") {
      for (auto& [name, m] : value.items()) view["maps"][name] = std::move(m);
    } else {
      view[key] = std::move(value);
    }
  }
}
MANAVA_DEMO_SECTION("scene", 0, sceneSection);

Runner setupDemo(CLI::App& sub) {
  auto out = std::make_shared<std::string>("manava-demo");
  auto scene_file = std::make_shared<std::string>(world::defaultScenePath().string());
  sub.add_option("--out", *out, "output folder for demo.json, report.md and report.html")->capture_default_str();
  sub.add_option("--scene", *scene_file, "scene to run on (default: the bundled two-humans-and-PR2 table)");
  auto as_json = std::make_shared<bool>(false);
  sub.add_flag("--json", *as_json, "print demo.json to stdout instead of the text report");
  auto no_timings = std::make_shared<bool>(false);
  addNoTimingsFlag(sub, *no_timings);
  sub.footer("Example: manava demo --out build/demo");
  return [out, scene_file, as_json, no_timings]() {
    checkOutputDir(*out, "--out");  // before any work: a bad target must not cost a whole run
    const world::Scene scene = world::loadScene(*scene_file);
    auto sections = demoSections();
    std::stable_sort(sections.begin(), sections.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
    nlohmann::json json = jsonDocument("demo");
    json["scene_file"] = *scene_file;
    json["sections"] = nlohmann::json::object();
    std::string report = "# manava demo\n\nScene file: `" + *scene_file + "`\n";
    const DemoContext ctx{scene, *out};
    nlohmann::json view{{"title", "manava demo: " + scene.name}, {"runs", nlohmann::json::array()}};
    nlohmann::json report_sections = nlohmann::json::array();
    for (const auto& spec : sections) {
      DemoSection s = spec.run(ctx);
      if (!*as_json) {
        std::printf("== %s\n%s\n", s.title.c_str(), s.text.c_str());
        std::fflush(stdout);
      }
      report += "\n## " + s.title + "\n\n```\n" + s.text + "```\n";
      json["sections"][spec.key] = std::move(s.json);
      report_sections.push_back({{"title", s.title}, {"text", s.text}});
      mergeView(view, std::move(s.view));
    }
    tidyNumbers(json);
    if (*no_timings) stripTimings(json);
    // Written only after every section succeeded: a failing run leaves no partial output.
    writeFileAtomic(std::filesystem::path(*out) / "demo.json", json.dump(2) + "\n");
    writeFileAtomic(std::filesystem::path(*out) / "report.md", report);
#ifdef MANAVA_HAS_VIEWER
    view["report"] = {{"sections", std::move(report_sections)},
                      {"timings", view.value("timings", nlohmann::json::array())}};
    view.erase("timings");
    writeFileAtomic(std::filesystem::path(*out) / "report.html",
                    viewer::selfContainedHtml(view, view["title"].get<std::string>()));
    const char* html = ", report.html";
#else
    const char* html = "";
#endif
    if (*as_json) {
      std::printf("%s\n", json.dump(2).c_str());
    } else {
      std::printf("wrote %s/demo.json, %s/report.md%s\n", out->c_str(), out->c_str(), html);
    }
    return 0;
  };
}

MANAVA_COMMAND("demo", "Run the main job on the bundled default scene and write its JSON and report", 0, setupDemo);

}  // namespace
}  // namespace manava::cli
