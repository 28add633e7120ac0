// `manava view [SCENE] [--run RUN.json ...] [--map MAP.yaml] [--facts F.json] [--affordances F.json]
// [--plan PLAN.json] [--port N] [--open] [--html OUT.html]`: the browser viewer (docs/viewer.md).
// Serves the page and one view document on 127.0.0.1 until SIGINT/SIGTERM, or writes the same
// page self-contained with --html.
#include <cstdio>
#include <cstdlib>

#include "command.h"
#include "manava/core/error.h"
#include "manava/core/file_checks.h"
#include "manava/core/file_io.h"
#include "manava/navigation/grid_map.h"
#include "manava/navigation/rules.h"
#include "manava/navigation/structure.h"
#include "manava/perspective/perspective_engine.h"
#include "manava/viewer/page.h"
#include "manava/viewer/server.h"
#include "manava/viewer/view_data.h"
#include "manava/world/scene_loader.h"

namespace manava::cli {
namespace {

struct ViewOptions {
  std::string scene = world::defaultScenePath().string();
  std::vector<std::string> runs;
  std::string map, facts, affordances, plan, html;
  int port = 8080;
  bool open = false;
};

nlohmann::json mapViewOf(const std::string& yaml) {
  const navigation::OccupancyGrid map = navigation::loadRosMap(yaml);
  return viewer::mapView(map, navigation::buildStructure(map));
}

/// The runs, with their maps (each loaded once) into view["maps"].
nlohmann::json runViews(const ViewOptions& o, nlohmann::json& maps) {
  nlohmann::json runs = nlohmann::json::array();
  for (const std::string& file : o.runs) {
    const nlohmann::json run = viewer::readJsonFile(file);
    // The run's own map (`manava navigate --json` names it) wins over --map (guide runs need it).
    std::string map = run.contains("map") && run["map"].is_string() ? run["map"].get<std::string>() : o.map;
    if (map.empty()) {
      throw InputError(
          InputIssue{{file, 0, 0}, "--map", "the run's map YAML (this RUN.json names no \"map\")", "nothing"});
    }
    runs.push_back(viewer::runViewFromJson(run, file, map));  // refuses a non-run before the map loads
    runs.back()["regions"] = viewer::regionsView(navigation::defaultRuleSet().proximity);
    if (!maps.contains(map)) maps[map] = mapViewOf(map);
  }
  return runs;
}

nlohmann::json viewDocument(const ViewOptions& o) {
  world::Scene scene = world::loadScene(o.scene);
  perspective::PerspectiveEngine engine(scene);
  engine.computeAll();
  nlohmann::json view{{"title", "manava view: " + scene.name},
                      {"scene", viewer::sceneView(scene)},
                      {"perspective", viewer::perspectiveView(engine)},
                      {"maps", nlohmann::json::object()}};
  view["runs"] = runViews(o, view["maps"]);
  if (!o.facts.empty()) view["facts"] = viewer::readJsonFile(o.facts);
  if (!o.affordances.empty()) view["affordances"] = viewer::readJsonFile(o.affordances);
  if (!o.plan.empty()) {
    view["plan"] = viewer::readJsonFile(o.plan);
    view["plan_view"] = viewer::planView(scene, view["plan"]);  // after the maps: moves the robot
  }
  return view;
}

Runner setupView(CLI::App& sub) {
  auto o = std::make_shared<ViewOptions>();
  sub.add_option("SCENE", o->scene, "scene YAML (default: the bundled two-humans-and-PR2 table)");
  sub.add_option("--run", o->runs, "a run from `manava navigate --json` or `manava guide --json` (repeatable)");
  sub.add_option("--map", o->map, "map YAML of runs that name none (guide runs)");
  sub.add_option("--facts", o->facts, "facts JSON (`manava facts --json`)");
  sub.add_option("--affordances", o->affordances, "affordance candidates JSON (`manava affordances --json`)");
  sub.add_option("--plan", o->plan, "manipulation plan JSON (`manava plan --json`)");
  sub.add_option("--port", o->port, "port on 127.0.0.1 (0: any free port)")->check(CLI::Range(0, 65535));
  sub.add_flag("--open", o->open, "open the page in the desktop's browser (xdg-open)");
  sub.add_option("--html", o->html, "write a self-contained page to this file instead of serving");
  return [o]() {
    // Before the libraries start worker threads: a stop signal must reach the server's waiter,
    // not end the process from a pool thread (it waits, pending, while the document is built).
    if (o->html.empty()) viewer::blockStopSignals();
    if (!o->html.empty()) checkOutputFile(o->html, "--html");  // before the document is built
    const nlohmann::json view = viewDocument(*o);
    if (!o->html.empty()) {
      writeFileAtomic(o->html, viewer::selfContainedHtml(view, view["title"].get<std::string>()));
      std::printf("wrote %s\n", o->html.c_str());
      return 0;
    }
    viewer::ViewServer server(viewer::serverAssets(view.dump()));
    const int port = server.bind(o->port);
    const std::string url = "http://" + std::string(viewer::kLoopbackHost) + ":" + std::to_string(port) + "/";
    std::printf("manava view: serving %s (Ctrl-C to stop)\n", url.c_str());
    std::fflush(stdout);
    if (o->open) {
      // The URL is ours (loopback, a number), so it needs no quoting beyond this.
      if (std::system(("xdg-open '" + url + "' >/dev/null 2>&1 &").c_str()) != 0)
        std::fprintf(stderr, "manava view: could not start xdg-open; open %s yourself\n", url.c_str());
    }
    const int sig = server.runUntilSignal();
    std::printf("manava view: stopped%s\n", sig != 0 ? " on a signal" : "");
    return 0;
  };
}

}  // namespace
}  // namespace manava::cli

MANAVA_COMMAND("view", "Browser viewer of a scene, its Mightability maps and navigation/guide runs (127.0.0.1)", 70,
               manava::cli::setupView);
