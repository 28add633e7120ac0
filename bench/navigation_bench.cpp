// Planning time of the socially-aware planner on the LAAS map (or the bundled synthetic map
// data/maps/corridor_door_hall when shared data is absent), beside plain A* in the same binary;
// the ratio is a counter. Cold = every cache dropped first; warm/replan = goal field cached.
// BM_CrowdPlan times one space-time search of the crowd mode among 10/20/40 seeded walkers.
#include <benchmark/benchmark.h>

#include <optional>

#include "manava/core/file_io.h"
#include "manava/core/random.h"
#include "manava/navigation/crowd_planner.h"
#include "manava/navigation/scenarios.h"
#include "manava/navigation/social_planner.h"

namespace {
using namespace manava::navigation;
using manava::Deadline;

struct Fixture {
  OccupancyGrid map;
  Structure structure;
  PlanRequest request;
  std::vector<PersonState> people;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    const auto laas = manava::sharedDataDir() / "maps" / "laas" / "map.yaml";
    const auto bundled = manava::dataDir() / "maps" / "corridor_door_hall.yaml";
    if (!manava::sharedDataDir().empty() && std::filesystem::exists(laas)) {
      x.map = loadRosMap(laas);
    } else if (std::filesystem::exists(bundled)) {
      x.map = loadRosMap(bundled);  // hall + corridor + door + room, shipped in data/maps
    } else {
      x.map = scriptedScenario("wide_hall")->map;
    }
    x.structure = buildStructure(x.map);
    // Start/goal: the two free cells with clearance >= 0.6 m farthest apart along x.
    int lo = -1, hi = -1;
    for (int i = 0; i < static_cast<int>(x.map.size()); ++i) {
      if (x.structure.field.dist_m[static_cast<std::size_t>(i)] < 0.6f) continue;
      if (lo < 0 || x.map.cellOf(i).x < x.map.cellOf(lo).x) lo = i;
      if (hi < 0 || x.map.cellOf(i).x > x.map.cellOf(hi).x) hi = i;
    }
    x.request.start_M = x.map.centre(x.map.cellOf(lo));
    x.request.goal_M = x.map.centre(x.map.cellOf(hi));
    return x;
  }();
  return f;
}

/// Plain A* at the robot radius, string-pulled: the in-binary reference of the ratios.
ShortestPlanner plainAStar(const Fixture& f) {
  return ShortestPlanner(f.map, f.structure, RuleSet{}.robot.radius_m, ShortestParams{.wall_margin_m = 0.0});
}

void BM_ShortestAStar(benchmark::State& st) {
  const Fixture& f = fixture();
  ShortestPlanner p = plainAStar(f);
  for (auto _ : st) benchmark::DoNotOptimize(p.plan(f.request, Deadline::never()));
}
BENCHMARK(BM_ShortestAStar)->Unit(benchmark::kMillisecond);

void BM_SocialPlanCold(benchmark::State& st) {
  // A full plan to a new goal: every cache (traversability, goal cost field) dropped first, so
  // the time includes the one Dijkstra over the map. Plain A* runs in the same loop for the ratio.
  const Fixture& f = fixture();
  SocialPlanner p(f.map, f.structure, RuleSet{});
  ShortestPlanner astar_ref = plainAStar(f);
  double social = 0, astar = 0;
  for (auto _ : st) {
    st.PauseTiming();
    p.invalidateCaches();
    st.ResumeTiming();
    const PlanResult s = p.plan(f.request, Deadline::never());
    st.PauseTiming();
    const PlanResult a = astar_ref.plan(f.request, Deadline::never());
    social += s.plan_ms;
    astar += a.plan_ms;
    st.counters["static_iterations"] = s.static_iterations;
    st.counters["ok"] = s.ok();
    st.ResumeTiming();
  }
  st.counters["ratio_vs_astar"] = astar > 0 ? social / astar : 0.0;
}
BENCHMARK(BM_SocialPlanCold)->Unit(benchmark::kMillisecond);

void BM_SocialPlanWarm(benchmark::State& st) {
  // The same request again: the goal field is cached, the path is read off by descent.
  const Fixture& f = fixture();
  SocialPlanner p(f.map, f.structure, RuleSet{});
  p.plan(f.request, Deadline::never());
  for (auto _ : st) benchmark::DoNotOptimize(p.plan(f.request, Deadline::never()));
  st.counters["field_builds"] = p.costFieldStats().builds;
}
BENCHMARK(BM_SocialPlanWarm)->Unit(benchmark::kMillisecond);

void BM_SocialReplanWithPerson(benchmark::State& st) {
  // A replan from a point 5 m along the path with a person walking towards the robot 4 m ahead.
  const Fixture& f = fixture();
  SocialPlanner p(f.map, f.structure, RuleSet{});
  const PlanResult base = plainAStar(f).plan(f.request, Deadline::never());
  PlanRequest r = f.request;
  const std::size_t k = std::min<std::size_t>(base.path_M.size() - 1, 100);
  r.start_M = base.path_M[k];
  const std::size_t h = std::min<std::size_t>(base.path_M.size() - 1, k + 80);
  PersonState person;
  person.id = 1;
  person.p_M = base.path_M[h];
  person.v_M = 0.9 * (base.path_M[k] - base.path_M[h]).normalized();
  r.people = {person};
  p.plan(f.request, Deadline::never());  // the robot planned to this goal when it set off: the field exists
  int wrong = 0;
  for (auto _ : st) {
    const PlanResult res = p.plan(r, Deadline::never());
    wrong += !res.ok();
    benchmark::DoNotOptimize(res);
  }
  st.counters["field_builds"] = p.costFieldStats().builds;
  st.counters["dynamic_milestones"] = static_cast<double>(p.plan(r, Deadline::never()).dynamic_milestones_M.size());
  st.counters["not_ok"] = wrong;
}
BENCHMARK(BM_SocialReplanWithPerson)->Unit(benchmark::kMillisecond);

void BM_CrowdPlan(benchmark::State& st) {
  // One search of the crowd mode on a 30 m x 20 m open space: the robot at (10, 10) heading for
  // (25, 10), N walkers (seeded) within 8 m of it, 0.8-1.4 m/s in random directions. Plain A* on
  // the planner fixture's map runs in the same loop for the ratio.
  const int n = static_cast<int>(st.range(0));
  const OccupancyGrid g = walledArea(30.0, 20.0);
  const Structure structure = buildStructure(g);
  const RuleSet rules;
  CrowdPlanner planner(g, structure, rules);
  const manava::Vec2 start(10, 10), goal(25, 10);
  manava::Rng rng(7);
  std::vector<PersonState> people;
  while (static_cast<int>(people.size()) < n) {
    PersonState h;
    h.id = static_cast<int>(people.size()) + 1;
    h.p_M = start + manava::Vec2(rng.uniform(-8, 8), rng.uniform(-8, 8));
    if ((h.p_M - start).norm() < 1.5 || (h.p_M - start).norm() > 8.0) continue;
    const double a = rng.uniform(-manava::kPi, manava::kPi);
    h.v_M = rng.uniform(0.8, 1.4) * manava::Vec2(std::cos(a), std::sin(a));
    people.push_back(h);
  }
  const auto to_go = [&](const manava::Vec2& p) { return (goal - p).norm(); };
  const Fixture& f = fixture();
  ShortestPlanner reference = plainAStar(f);
  double crowd = 0, astar = 0;
  int expansions = 0;
  for (auto _ : st) {
    const CrowdPlan c = planner.plan(start, 0.0, 0.7, people, to_go, manava::Deadline::never());
    st.PauseTiming();
    const PlanResult a = reference.plan(f.request, Deadline::never());
    crowd += c.plan_ms;
    astar += a.plan_ms;
    expansions = c.expansions;
    st.ResumeTiming();
  }
  st.counters["expansions"] = expansions;
  st.counters["ratio_vs_astar"] = astar > 0 ? crowd / astar : 0.0;
}
BENCHMARK(BM_CrowdPlan)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);

void BM_BuildStructure(benchmark::State& st) {
  const Fixture& f = fixture();
  for (auto _ : st) benchmark::DoNotOptimize(buildStructure(f.map));
}
BENCHMARK(BM_BuildStructure)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
