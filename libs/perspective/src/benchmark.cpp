// Benchmark runner: grid set-up, all maps (every agent, every virtual state), one object moved,
// and the naive reference in the same run, plus the cell-size x agent-count scaling table.
#include "manava/perspective/benchmark.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "manava/core/deadline.h"
#include "manava/perspective/accuracy.h"
#include "manava/perspective/perspective_engine.h"
#include "manava/world/scene_loader.h"

namespace manava::perspective {

namespace {

/// The default scene's furniture and objects with `agents` seated humans / the PR2 around the table.
std::string scalingScene(double cell, int agents) {
  std::string s = fmt::format(
      "name: scaling\nworkspace: {{min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: {}}}\nobjects:\n"
      "  - {{id: table, type: furniture, shape: {{box: [1.2, 0.8, 0.73]}}, pose: {{xyz: [0, 0, 0.365]}}}}\n"
      "  - {{id: box, type: object, shape: {{box: [0.25, 0.2, 0.25]}}, pose: {{xyz: [0.1, 0.15, 0.855]}}}}\n"
      "  - {{id: tape, type: object, shape: {{cylinder: {{radius: 0.05, height: 0.03}}}}, pose: {{xyz: [0.2, 0.22, "
      "0.745]}}}}\n"
      "  - {{id: bottle, type: object, shape: {{cylinder: {{radius: 0.035, height: 0.25}}}}, pose: {{xyz: [-0.3, -0.1, "
      "0.855]}}}}\n"
      "agents:\n",
      cell);
  // Seats: two ends and three along each long side, facing the table; the PR2 stands at -x.
  const double seats[8][3] = {{0.95, 0.3, 180}, {0.0, 0.85, -90}, {-1.0, 0.0, 0},    {0.95, -0.3, 180},
                              {0.0, -0.85, 90}, {0.4, 0.85, -90}, {-0.4, -0.85, 90}, {-0.4, 0.85, -90}};
  for (int i = 0; i < agents; ++i) {
    if (i == 2)
      s += "  - {id: pr2, type: robot, model: pr2, posture: rest, pose: {xyz: [-1.0, 0, 0], rpy: [0, 0, 0]}, joints: "
           "{torso_lift: "
           "0.1}}\n";
    else
      s += fmt::format(
          "  - {{id: human{}, type: human, posture: sitting, height: 1.75, pose: {{xyz: [{}, {}, 0], rpy: [0, 0, "
          "{}]}}}}\n",
          i, seats[i][0], seats[i][1], seats[i][2]);
  }
  return s;
}

template <class F>
double bestOf(int repeats, F&& f) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    Stopwatch sw;
    f();
    best = std::min(best, sw.elapsedMs());
  }
  return best;
}

/// Per scene, agent and ability: verdict / least-effort mismatches and the worst map agreement.
nlohmann::json accuracySummary(const nlohmann::json& a) {
  nlohmann::json s{{"scene", a["scene"]},
                   {"verdict_mismatches", a["verdict_mismatches"]},
                   {"least_mismatches", a["least_mismatches"]},
                   {"min_map_agreement", a["min_map_agreement"]},
                   {"min_map_iou", a["min_map_iou"]},
                   {"fast_ms", a["fast_ms"]},
                   {"reference_ms", a["reference_ms"]}};
  for (const auto& ag : a["agents"])
    for (const char* ab : {"see", "reach"}) {
      const auto& x = ag[ab];
      double agree = 1.0;
      for (const auto& v : x["map_agreement"]) agree = std::min(agree, v.get<double>());
      s["agents"][ag["id"].get<std::string>()][ab] = {{"verdict_mismatches", x["verdict_mismatches"]},
                                                      {"least_mismatches", x["least_mismatches"]},
                                                      {"min_map_agreement", agree},
                                                      {"map_agreement", x["map_agreement"]}};
    }
  return s;
}

nlohmann::json accuracySection(int random_scenes) {
  nlohmann::json acc;
  acc["radius_m"] = 3.0;
  acc["scenes"] = nlohmann::json::array();
  std::vector<std::filesystem::path> files;
  for (const auto& f : std::filesystem::directory_iterator(world::defaultScenePath().parent_path()))
    if (f.path().extension() == ".yaml") files.push_back(f.path());
  std::sort(files.begin(), files.end());
  int verdicts = 0, least = 0;
  double worst = 1.0;
  for (const auto& f : files) {
    const nlohmann::json a = perspectiveAccuracy(world::loadScene(f));
    verdicts += a["verdict_mismatches"].get<int>();
    least += a["least_mismatches"].get<int>();
    worst = std::min(worst, a["min_map_agreement"].get<double>());
    acc["scenes"].push_back(accuracySummary(a));
  }
  nlohmann::json rnd{{"scenes", random_scenes}, {"seeds", nlohmann::json::array({1, random_scenes})}};
  int rv = 0, rl = 0;
  double rworst = 1.0, rsum = 0, riou = 1.0;
  for (int seed = 1; seed <= random_scenes; ++seed) {
    const nlohmann::json a = perspectiveAccuracy(world::parseScene(
        randomPerspectiveScene(static_cast<std::uint64_t>(seed)), "random", world::defaultScenePath().parent_path()));
    rv += a["verdict_mismatches"].get<int>();
    rl += a["least_mismatches"].get<int>();
    rworst = std::min(rworst, a["min_map_agreement"].get<double>());
    riou = std::min(riou, a["min_map_iou"].get<double>());
    rsum += a["min_map_agreement"].get<double>();
  }
  rnd["verdict_mismatches"] = rv;
  rnd["least_mismatches"] = rl;
  rnd["min_map_agreement"] = rworst;
  rnd["mean_min_map_agreement"] = random_scenes > 0 ? rsum / random_scenes : 1.0;
  rnd["min_map_iou"] = riou;
  acc["random"] = rnd;
  acc["verdict_mismatches"] = verdicts + rv;
  acc["least_mismatches"] = least + rl;
  acc["min_map_agreement"] = std::min(worst, rworst);
  return acc;
}

}  // namespace

nlohmann::json runPerspectiveBenchmark(const PerspectiveBenchRequest& req) {
  const std::filesystem::path path = req.scene.empty() ? world::defaultScenePath() : req.scene;
  world::Scene scene = world::loadScene(path);
  nlohmann::json j;
  j["scene"] = path.filename().string();
  j["repeats"] = req.repeats;
  const int rep = std::max(1, req.repeats);
  j["grid_ms"] = bestOf(rep, [&] { WorkspaceGrid g(scene); });
  {
    // Cold: a fresh engine's first computation (stencils, fans and caches built from nothing).
    double cold = 1e300, cold_total = 1e300;
    for (int r = 0; r < rep; ++r) {
      Stopwatch total;
      PerspectiveEngine fresh(scene);
      Stopwatch sw;
      fresh.computeAll();
      cold = std::min(cold, sw.elapsedMs());
      cold_total = std::min(cold_total, total.elapsedMs());
    }
    j["cold_ms"] = cold;
    j["cold_total_ms"] = cold_total;
  }
  PerspectiveEngine engine(scene);
  j["maps_ms"] = bestOf(rep, [&] { engine.computeAll(); });
  j["states_ms"] = engine.timing().states_ms;
  std::size_t states = 0;
  for (const auto& a : engine.agents()) states += a.states.size();
  j["states"] = states;
  j["cells"] = engine.grid().cellCount();
  // One object moved: the tape (or the first object) 5 cm along x and back, each an update().
  const auto objs = engine.objects();
  if (!objs.empty()) {
    EntityId moved = objs.front();
    if (auto t = scene.findEntity("tape")) moved = *t;
    const Pose X0 = scene.entity(moved).X_WE;
    Pose X1 = X0;
    X1.translation().x() += 0.05;
    bool flip = false;
    j["object_moved_ms"] = bestOf(rep * 2, [&] {
      scene.setEntityPose(moved, flip ? X0 : X1);
      flip = !flip;
      engine.update({{moved}, {}, {}});
    });
    scene.setEntityPose(moved, X0);
    engine.update({{moved}, {}, {}});
    j["object_moved"] = scene.entity(moved).name;
  }
  const double naive = bestOf(1, [&] { engine.computeAll({.naive = true}); });
  j["naive_maps_ms"] = naive;
  j["ratio"] = naive / std::max(1e-9, j["maps_ms"].get<double>());
  j["reference_ms"] = naive;
  if (req.accuracy_random_scenes >= 0) j["accuracy"] = accuracySection(req.accuracy_random_scenes);
  if (req.scaling) {
    j["scaling"] = nlohmann::json::array();
    for (double cell : {0.10, 0.05, 0.025})
      for (int agents : {1, 3, 8}) {
        world::Scene s =
            world::parseScene(scalingScene(cell, agents), "scaling", world::defaultScenePath().parent_path());
        double grid_ms = 0;
        std::unique_ptr<PerspectiveEngine> e;
        grid_ms = bestOf(1, [&] { e = std::make_unique<PerspectiveEngine>(s); });
        const double maps_ms = bestOf(cell < 0.04 ? 1 : std::min(rep, 3), [&] { e->computeAll(); });
        j["scaling"].push_back({{"cell", cell},
                                {"agents", agents},
                                {"cells", e->grid().cellCount()},
                                {"grid_ms", e->timing().grid_ms},
                                {"engine_setup_ms", grid_ms},
                                {"maps_ms", maps_ms}});
      }
  }
  return j;
}

}  // namespace manava::perspective
