// Google Benchmark for the guide: belief evaluation, meeting-point prediction, a whole guided run.
#include <benchmark/benchmark.h>

#include "manava/guide/guide_run.h"
#include "manava/navigation/structure.h"

namespace {

using namespace manava;

void BM_BeliefEvaluate(benchmark::State& state) {
  const guide::VarianceSet v;
  double acc = 0.0;
  double x = 0.0;
  for (auto _ : state) {
    x += 1e-3;
    acc += guide::evaluateBelief(Vec2(1.0 + x, 0.3), 0.7, Vec2(0, 0), 0.2, 0.8, v).distance2();
  }
  benchmark::DoNotOptimize(acc);
}
BENCHMARK(BM_BeliefEvaluate);

void BM_MeetingPoint(benchmark::State& state) {
  const guide::GuideScenario sc = guide::syntheticHallScenario();
  const navigation::Structure st = navigation::buildStructure(sc.map);
  navigation::GridSearch search(sc.map, st);
  const guide::GuideParams p = guide::defaultGuideParams();
  navigation::PersonState h;
  h.p_M = Vec2(12.0, 7.0);
  h.v_M = Vec2(0.6, 0.8);
  for (auto _ : state) benchmark::DoNotOptimize(guide::predictMeetingPoint(h, Vec2(8.0, 4.5), 0.9, search, p, 0.3));
}
BENCHMARK(BM_MeetingPoint)->Unit(benchmark::kMicrosecond);

void BM_GuidedRun(benchmark::State& state, const char* person) {
  const guide::GuideScenario sc = guide::syntheticHallScenario(person);
  const guide::GuideParams p = guide::defaultGuideParams();
  const navigation::RuleSet r = navigation::defaultRuleSet();
  for (auto _ : state) benchmark::DoNotOptimize(guide::runGuide(sc, guide::ControllerKind::kGuide, 1, p, r).metrics);
}
BENCHMARK_CAPTURE(BM_GuidedRun, follow, "follow")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GuidedRun, leave, "leave")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GuidedRun, disappear, "disappear")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
