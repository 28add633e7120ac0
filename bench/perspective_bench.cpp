// Perspective engine benchmarks (Google Benchmark): grid set-up, all maps, one object moved and the
// naive reference on the default scene; the optimised/naive ratio is a counter of the naive case.
#include <benchmark/benchmark.h>

#include "manava/core/deadline.h"
#include "manava/perspective/perspective_engine.h"
#include "manava/world/scene_loader.h"

namespace {

using manava::perspective::PerspectiveEngine;

manava::world::Scene& scene() {
  static manava::world::Scene s = manava::world::loadScene(manava::world::defaultScenePath());
  return s;
}

void BM_GridSetup(benchmark::State& st) {
  for (auto _ : st) {
    manava::perspective::WorkspaceGrid g(scene());
    benchmark::DoNotOptimize(g.cellCount());
  }
}
BENCHMARK(BM_GridSetup)->Unit(benchmark::kMillisecond);

void BM_AllMaps(benchmark::State& st) {
  PerspectiveEngine e(scene());
  for (auto _ : st) e.computeAll();
  st.counters["agents"] = static_cast<double>(e.agents().size());
}
BENCHMARK(BM_AllMaps)->Unit(benchmark::kMillisecond);

// Cold: a fresh engine each time (grid, states, stencils, buffers), its first computation.
void BM_AllMapsCold(benchmark::State& st) {
  for (auto _ : st) {
    PerspectiveEngine e(scene());
    e.computeAll();
    benchmark::DoNotOptimize(e.agents().size());
  }
}
BENCHMARK(BM_AllMapsCold)->Unit(benchmark::kMillisecond);

void BM_ObjectMoved(benchmark::State& st) {
  manava::world::Scene& s = scene();
  PerspectiveEngine e(s);
  e.computeAll();
  const manava::EntityId tape = *s.findEntity("tape");
  const manava::Pose X0 = s.entity(tape).X_WE;
  manava::Pose X1 = X0;
  X1.translation().x() += 0.05;
  bool flip = false;
  for (auto _ : st) {
    s.setEntityPose(tape, flip ? X0 : X1);
    flip = !flip;
    e.update({{tape}, {}, {}});
  }
  s.setEntityPose(tape, X0);
}
BENCHMARK(BM_ObjectMoved)->Unit(benchmark::kMillisecond);

void BM_AllMapsNaiveReference(benchmark::State& st) {
  PerspectiveEngine e(scene());
  e.computeAll();  // warm: stencils and buffers, as in BM_AllMaps and `manava bench perspective`
  manava::Stopwatch opt;
  e.computeAll();
  const double opt_ms = opt.elapsedMs();
  double naive_ms = 0;
  for (auto _ : st) {
    manava::Stopwatch sw;
    e.computeAll({.naive = true});
    naive_ms = sw.elapsedMs();
  }
  st.counters["ratio"] = naive_ms / opt_ms;
}
BENCHMARK(BM_AllMapsNaiveReference)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
