// Affordance benchmarks (Google Benchmark): the six agent–agent tasks for every ordered agent pair
// of the default scene on existing Mightability Maps (bitset algebra) against the per-cell scalar
// reference, the least-effort loop, and the grasp database cold build / warm load of the bottle.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include "manava/affordance/object_database.h"
#include "manava/affordance/tasks.h"
#include "manava/core/file_io.h"
#include "manava/world/scene_loader.h"

namespace {

using namespace manava;
using namespace manava::affordance;

struct Setup {
  world::Scene scene = world::loadScene(world::defaultScenePath());
  std::unique_ptr<perspective::PerspectiveEngine> engine;
  std::unique_ptr<TaskEvaluator> ev;
  std::vector<TaskQuery> queries;
  Setup() {
    engine = std::make_unique<perspective::PerspectiveEngine>(scene);
    engine->computeAll();
    ev = std::make_unique<TaskEvaluator>(*engine);
    const auto bottle = scene.findEntity("bottle");
    std::vector<AgentId> agents;
    for (std::size_t i = 0; i < scene.agents().size(); ++i) agents.emplace_back(static_cast<std::uint32_t>(i));
    for (AgentId p : agents)
      for (AgentId t : agents)
        if (p != t)
          for (const auto& n : ev->library().names()) queries.push_back({n, p, t, bottle});
    ev->prepare(agents, bottle);
  }
};

Setup& setup() {
  static Setup s;
  return s;
}

void BM_AllTasksAllPairs_Bitset(benchmark::State& st) {
  auto& s = setup();
  const AgentEfforts top = effortsAtStep(2);
  for (auto _ : st)
    for (const auto& q : s.queries) benchmark::DoNotOptimize(s.ev->evaluate(q, top, top, false).cells.count());
  st.counters["evaluations"] = static_cast<double>(s.queries.size());
}
BENCHMARK(BM_AllTasksAllPairs_Bitset)->Unit(benchmark::kMillisecond);

void BM_AllTasksAllPairs_Scalar(benchmark::State& st) {
  auto& s = setup();
  const AgentEfforts top = effortsAtStep(2);
  for (auto _ : st)
    for (const auto& q : s.queries) benchmark::DoNotOptimize(s.ev->scalarCount(q, top, top));
}
BENCHMARK(BM_AllTasksAllPairs_Scalar)->Unit(benchmark::kMillisecond);

void BM_AllTasksAllPairs_LeastEffort(benchmark::State& st) {
  auto& s = setup();
  for (auto _ : st)
    for (const auto& q : s.queries)
      benchmark::DoNotOptimize(
          s.ev->leastEffort(q, s.engine->agent(q.performer).caps, s.engine->agent(q.target).caps).candidates.size());
}
BENCHMARK(BM_AllTasksAllPairs_LeastEffort)->Unit(benchmark::kMillisecond);

void BM_GraspDatabase(benchmark::State& st) {
  const bool warm = st.range(0) == 1;
  const auto dir = std::filesystem::temp_directory_path() / ("manava_grasp_bench_" + std::to_string(::getpid()));
  const world::Shape bottle = world::Cylinder{0.035, 0.25};
  if (warm) ObjectDatabase(dir, dataDir()).get(bottle, "pr2", "bottle");
  for (auto _ : st) {
    if (!warm) {
      st.PauseTiming();
      std::filesystem::remove_all(dir);
      st.ResumeTiming();
    }
    ObjectDatabase db(dir, dataDir());
    benchmark::DoNotOptimize(db.get(bottle, "pr2", "bottle").grasps.size());
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_GraspDatabase)->Arg(0)->Arg(1)->ArgNames({"warm"})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
