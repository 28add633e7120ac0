// Scale of the socially-aware planner (issue 16, "Scale"): structure build, incremental update and
// cold social plan on the LAAS map upsampled 1x / 2x / 4x per axis (0.8 M / 3.3 M / 13.1 M
// cells), the coarse-to-fine plan beside the exact full-grid plan in the same loop, and the cost
// ratio of the two over random start/goal pairs on every bundled real map.
//
//   MANAVA_NAV_SCALE=1,2,4   factors to run (default 1: the CTest smoke run stays short)
//   MANAVA_NAV_PAIRS=50      pairs per real map for BM_CostRatio (default 4)
//
// Needs the shared data (maps/laas etc.); without it every benchmark skips with a message.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "manava/core/file_io.h"
#include "manava/core/random.h"
#include "manava/navigation/social_planner.h"

namespace {
using namespace manava::navigation;
using manava::Deadline;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

/// CPU time of this thread in ms: on a loaded machine (other builds sharing the cores) it shows
/// what the wall clock would be on a quiet one, short of memory-bandwidth contention.
double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

std::filesystem::path mapPath(const std::string& name) {
  if (manava::sharedDataDir().empty()) return {};
  const auto p = manava::sharedDataDir() / "maps" / name / "map.yaml";
  return std::filesystem::exists(p) ? p : std::filesystem::path{};
}

/// Every cell split into f x f cells of the same state (same metric map, finer resolution).
OccupancyGrid upsample(const OccupancyGrid& g, int f) {
  if (f == 1) return g;
  OccupancyGrid o(g.width() * f, g.height() * f, g.resolution() / f, g.origin());
  for (int y = 0; y < o.height(); ++y)
    for (int x = 0; x < o.width(); ++x) o.set({x, y}, g.at(Cell{x / f, y / f}));
  return o;
}

struct Scaled {
  OccupancyGrid map;
  Structure structure;
  PlanRequest request;
};

/// LAAS at factor f with its structure; start/goal: the free cells of clearance >= 0.6 m farthest
/// apart along x (the fixture of navigation_bench.cpp).
const Scaled* laas(int f) {
  static std::map<int, std::unique_ptr<Scaled>> cache;
  if (auto it = cache.find(f); it != cache.end()) return it->second.get();
  const auto path = mapPath("laas");
  if (path.empty()) return nullptr;
  auto s = std::make_unique<Scaled>();
  s->map = upsample(loadRosMap(path), f);
  s->structure = buildStructure(s->map);
  int lo = -1, hi = -1;
  for (int i = 0; i < static_cast<int>(s->map.size()); ++i) {
    if (s->structure.field.dist_m[static_cast<std::size_t>(i)] < 0.6f) continue;
    if (lo < 0 || s->map.cellOf(i).x < s->map.cellOf(lo).x) lo = i;
    if (hi < 0 || s->map.cellOf(i).x > s->map.cellOf(hi).x) hi = i;
  }
  s->request.start_M = s->map.centre(s->map.cellOf(lo));
  s->request.goal_M = s->map.centre(s->map.cellOf(hi));
  return cache.emplace(f, std::move(s)).first->second.get();
}

CoarseToFineParams forced(bool on) {
  CoarseToFineParams p;
  p.enabled = on;
  p.min_cells = 0;
  return p;
}

void BM_ScaleStructure(benchmark::State& st, int f) {
  const Scaled* s = laas(f);
  if (!s) return st.SkipWithError("shared data absent (maps/laas)");
  double cpu = 0.0;
  int n = 0;
  for (auto _ : st) {
    const auto t = Clock::now();
    const double c0 = threadCpuMs();
    benchmark::DoNotOptimize(buildStructure(s->map));
    cpu += threadCpuMs() - c0;
    ++n;
    st.SetIterationTime(msSince(t) / 1e3);
  }
  st.counters["cells"] = static_cast<double>(s->map.size());
  st.counters["cpu_ms"] = cpu / n;
}

void BM_ScaleIncremental(benchmark::State& st, int f) {
  // A 1 m x 1 m box appears in the free space next to the plan's start, then goes again: both
  // edits by updateStructure; the counter full_ms is one full build for the ratio.
  const Scaled* s = laas(f);
  if (!s) return st.SkipWithError("shared data absent (maps/laas)");
  OccupancyGrid g = s->map;
  Structure str = s->structure;
  const Cell c = g.cellAt(s->request.start_M);
  const int half = static_cast<int>(0.5 / g.resolution());
  const CellWindow win{{c.x + 2 * half, c.y - half}, {c.x + 4 * half, c.y + half}};
  double edit_ms = 0.0, edit_cpu = 0.0;
  int edits = 0;
  for (auto _ : st) {
    const auto t = Clock::now();
    const double c0 = threadCpuMs();
    for (const CellState state : {CellState::kOccupied, CellState::kFree}) {
      for (int y = win.lo.y; y <= win.hi.y; ++y)
        for (int x = win.lo.x; x <= win.hi.x; ++x)
          if (s->map.at(Cell{x, y}) == CellState::kFree) g.set({x, y}, state);
      updateStructure(str, g, win);
      ++edits;
    }
    edit_ms += msSince(t);
    edit_cpu += threadCpuMs() - c0;
    st.SetIterationTime(msSince(t) / 1e3);
  }
  const auto t = Clock::now();
  const double c0 = threadCpuMs();
  benchmark::DoNotOptimize(buildStructure(g));
  const double full = msSince(t);
  st.counters["full_cpu_ms"] = threadCpuMs() - c0;
  st.counters["cpu_ms_per_edit"] = edit_cpu / std::max(1, edits);
  st.counters["ms_per_edit"] = edit_ms / std::max(1, edits);
  st.counters["full_ms"] = full;
  st.counters["ratio_full_vs_edit"] = full / std::max(1e-9, edit_ms / std::max(1, edits));
}

void BM_ScalePlanCold(benchmark::State& st, int f) {
  // Cold = a new goal: the planner's caches (traversability, goal field) are dropped before each
  // plan, the structure stays. The exact full-grid plan runs in the same loop (counter exact_ms).
  const Scaled* s = laas(f);
  if (!s) return st.SkipWithError("shared data absent (maps/laas)");
  SocialPlanner c2f(s->map, s->structure, RuleSet{});
  SocialPlanner exact(s->map, s->structure, RuleSet{});
  c2f.setCoarseToFine(CoarseToFineParams{});  // the default: on from 2 M cells
  exact.setCoarseToFine(forced(false));
  c2f.plan(s->request, Deadline::never());  // first touch of the planners' grid-sized buffers
  exact.plan(s->request, Deadline::never());
  double c2f_ms = 0, exact_ms = 0, ratio = 0, c2f_cpu = 0, exact_cpu = 0;
  int n = 0, not_ok = 0;
  for (auto _ : st) {
    c2f.invalidateCaches();
    auto t = Clock::now();
    double c0 = threadCpuMs();
    const PlanResult a = c2f.plan(s->request, Deadline::never());
    const double ta = msSince(t);
    c2f_cpu += threadCpuMs() - c0;
    st.SetIterationTime(ta / 1e3);
    exact.invalidateCaches();
    t = Clock::now();
    c0 = threadCpuMs();
    const PlanResult b = exact.plan(s->request, Deadline::never());
    exact_ms += msSince(t);
    exact_cpu += threadCpuMs() - c0;
    c2f_ms += ta;
    not_ok += !a.ok() || !b.ok();
    ratio = b.length_m > 0 ? a.length_m / b.length_m : 0.0;
    ++n;
  }
  st.counters["cells"] = static_cast<double>(s->map.size());
  st.counters["c2f_ms"] = c2f_ms / n;
  st.counters["exact_ms"] = exact_ms / n;
  st.counters["c2f_cpu_ms"] = c2f_cpu / n;
  st.counters["exact_cpu_ms"] = exact_cpu / n;
  st.counters["speedup"] = exact_ms / std::max(1e-9, c2f_ms);
  st.counters["length_ratio"] = ratio;
  st.counters["corridor_builds"] = c2f.costFieldStats().corridor_builds;
  st.counters["corridor_cells"] = c2f.costFieldStats().corridor_cells;
  st.counters["fallbacks"] = c2f.costFieldStats().corridor_fallbacks;
  st.counters["not_ok"] = not_ok;
}

int envInt(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::max(1, std::atoi(v)) : fallback;
}

void BM_CostRatio(benchmark::State& st) {
  // Social plan length, coarse-to-fine forced on (every map is below the default 2 M cells)
  // against the exact full-grid plan, over seeded start/goal pairs (clearance >= 0.5 m, >= 5 m
  // apart) on every bundled real map.
  const int per_map = envInt("MANAVA_NAV_PAIRS", 4);
  std::vector<double> ratios;
  int pairs = 0, mismatch = 0, fallbacks = 0, relaxed = 0;
  for (auto _ : st) {
    ratios.clear();
    pairs = mismatch = fallbacks = relaxed = 0;
    for (const char* name : {"laas", "willow_garage", "hunav_cafe", "hunav_bookstore", "hunav_small_house"}) {
      const auto path = mapPath(name);
      if (path.empty()) continue;
      const OccupancyGrid g = loadRosMap(path);
      const Structure s = buildStructure(g);
      std::vector<int> free;
      for (int i = 0; i < static_cast<int>(g.size()); ++i)
        if (s.field.dist_m[static_cast<std::size_t>(i)] >= 0.5f) free.push_back(i);
      if (free.size() < 2) continue;
      SocialPlanner c2f(g, s, RuleSet{});
      SocialPlanner exact(g, s, RuleSet{});
      c2f.setCoarseToFine(forced(true));
      exact.setCoarseToFine(forced(false));
      manava::Rng rng(16);
      for (int k = 0, tries = 0; k < per_map && tries < 50 * per_map; ++tries) {
        PlanRequest r;
        r.start_M = g.centre(g.cellOf(free[static_cast<std::size_t>(rng.uniformInt(0, int(free.size()) - 1))]));
        r.goal_M = g.centre(g.cellOf(free[static_cast<std::size_t>(rng.uniformInt(0, int(free.size()) - 1))]));
        if ((r.goal_M - r.start_M).norm() < 5.0) continue;
        ++k;
        c2f.invalidateCaches();
        exact.invalidateCaches();
        const PlanResult a = c2f.plan(r, Deadline::never());
        const PlanResult b = exact.plan(r, Deadline::never());
        ++pairs;
        mismatch += a.status != b.status || a.relaxed_rules != b.relaxed_rules;
        relaxed += !b.relaxed_rules.empty();
        if (a.ok() && b.ok() && b.length_m > 0) ratios.push_back(a.length_m / b.length_m);
      }
      fallbacks += c2f.costFieldStats().corridor_fallbacks;
    }
  }
  if (pairs == 0) return st.SkipWithError("shared data absent (maps/*)");
  std::sort(ratios.begin(), ratios.end());
  st.counters["pairs"] = pairs;
  st.counters["compared"] = static_cast<double>(ratios.size());
  st.counters["median_ratio"] = ratios.empty() ? 0.0 : ratios[ratios.size() / 2];
  st.counters["max_ratio"] = ratios.empty() ? 0.0 : ratios.back();
  st.counters["min_ratio"] = ratios.empty() ? 0.0 : ratios.front();
  st.counters["status_mismatch"] = mismatch;
  st.counters["c3_relaxed"] = relaxed;
  st.counters["fallbacks"] = fallbacks;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> factors;
  {
    const char* v = std::getenv("MANAVA_NAV_SCALE");
    std::stringstream ss(v && *v ? v : "1");
    for (std::string item; std::getline(ss, item, ',');)
      if (const int f = std::atoi(item.c_str()); f >= 1 && f <= 8) factors.push_back(f);
  }
  for (const int f : factors) {
    const std::string tag = "/" + std::to_string(f) + "x";
    const int iters = f >= 4 ? 2 : 3;
    benchmark::RegisterBenchmark(("BM_ScaleStructure" + tag).c_str(), BM_ScaleStructure, f)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond)
        ->Iterations(iters);
    benchmark::RegisterBenchmark(("BM_ScaleIncremental" + tag).c_str(), BM_ScaleIncremental, f)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond)
        ->Iterations(iters);
    benchmark::RegisterBenchmark(("BM_ScalePlanCold" + tag).c_str(), BM_ScalePlanCold, f)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond)
        ->Iterations(5);
  }
  benchmark::RegisterBenchmark("BM_CostRatio", BM_CostRatio)->Unit(benchmark::kMillisecond)->Iterations(1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
