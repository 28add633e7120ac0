// The affordance benchmark (docs/affordance.md "Benchmark"): best-of-repeats wall times, one core.
#include "manava/affordance/benchmark.h"

#include <time.h>
#include <unistd.h>

#include "manava/affordance/object_database.h"
#include "manava/affordance/tasks.h"
#include "manava/core/file_io.h"
#include "manava/world/scene_loader.h"

namespace manava::affordance {

namespace {

// CPU time of this thread (ms): the machine the benchmark runs on may be shared, and the budget
// of the issue is "on one core".
double cpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

template <class F>
double bestMs(int repeats, F&& f) {
  double best = 1e300;
  for (int r = 0; r < std::max(1, repeats); ++r) {
    const double t0 = cpuMs();
    f();
    best = std::min(best, cpuMs() - t0);
  }
  return best;
}

}  // namespace

nlohmann::json runAffordanceBenchmark(const AffordanceBenchRequest& req) {
  const world::Scene scene = world::loadScene(req.scene.empty() ? world::defaultScenePath() : req.scene);
  perspective::PerspectiveEngine engine(scene);
  engine.computeAll();
  std::optional<EntityId> object;
  if (!req.object.empty()) object = scene.findEntity(req.object);
  TaskEvaluator ev(engine);
  std::vector<AgentId> agents;
  for (std::size_t i = 0; i < scene.agents().size(); ++i) agents.emplace_back(static_cast<std::uint32_t>(i));
  std::vector<TaskQuery> queries;
  for (AgentId p : agents)
    for (AgentId t : agents)
      if (p != t)
        for (const auto& name : ev.library().names()) queries.push_back({name, p, t, object});
  nlohmann::json j;
  j["scene"] = scene.name;
  j["clock"] = "thread_cpu";
  j["cells"] = engine.grid().cellCount();
  j["pairs"] = agents.size() * (agents.size() - 1);
  j["tasks"] = ev.library().names().size();
  j["evaluations"] = queries.size();
  j["prepare_ms"] = bestMs(1, [&] { ev.prepare(agents, object); });
  // Fixed efforts: every agent at its highest step (Head_Torso see, Whole_Body reach) — the
  // largest sets, so the most cells for the scalar loop too.
  const AgentEfforts top = effortsAtStep(2);
  std::vector<std::size_t> bit_counts(queries.size()), scalar_counts(queries.size());
  j["tasks_ms"] = bestMs(req.repeats, [&] {
    for (std::size_t i = 0; i < queries.size(); ++i)
      bit_counts[i] = ev.evaluate(queries[i], top, top, false).cells.count();
  });
  j["scalar_ms"] = bestMs(req.repeats, [&] {
    for (std::size_t i = 0; i < queries.size(); ++i) scalar_counts[i] = ev.scalarCount(queries[i], top, top);
  });
  j["ratio"] = j["scalar_ms"].get<double>() / std::max(1e-9, j["tasks_ms"].get<double>());
  j["counts_equal"] = bit_counts == scalar_counts;
  std::size_t total = 0;
  for (auto n : bit_counts) total += n;
  j["candidates_total"] = total;
  j["least_effort_ms"] = bestMs(req.repeats, [&] {
    for (const auto& q : queries) ev.leastEffort(q, engine.agent(q.performer).caps, engine.agent(q.target).caps);
  });
  auto& gs = j["grasps"] = nlohmann::json::array();
  if (req.grasps) {
    const auto dir = std::filesystem::temp_directory_path() / ("manava_bench_grasps_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    for (const auto& ent : scene.entities()) {
      if (ent.kind != world::EntityKind::Object || !ent.props.graspable) continue;
      for (const std::string hand : {"pr2", "human"}) {
        ObjectDatabase cold(dir, dataDir());
        const double t0 = cpuMs();
        const auto& p = cold.get(ent.shape, hand, ent.name);
        const double cold_ms = cpuMs() - t0;
        const double warm_ms = bestMs(req.repeats, [&] {
          ObjectDatabase warm(dir, dataDir());
          warm.get(ent.shape, hand, ent.name);
        });
        gs.push_back({{"object", ent.name},
                      {"hand", hand},
                      {"grasps", p.grasps.size()},
                      {"placements", p.placements.size()},
                      {"cold_ms", cold_ms},
                      {"warm_ms", warm_ms}});
      }
    }
    std::filesystem::remove_all(dir);
  }
  return j;
}

}  // namespace manava::affordance
