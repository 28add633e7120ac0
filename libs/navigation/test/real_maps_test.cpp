// The social planner on the real building maps (shared data; skipped when absent): on far-apart
// start/goal pairs it used to fail on 9 of 17 (rule C.3 blocks the 0.6–0.8 m passages) where the
// shortest path exists. Now every pair the shortest planner solves gets a social path, and a path
// that needed C.3 relaxed says so.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "manava/core/file_io.h"
#include "manava/navigation/social_planner.h"

namespace manava::navigation {
namespace {

namespace fs = std::filesystem;

/// Far-apart pairs among the cells with clearance >= 0.5 m of the region of the widest cell:
/// the extremes in x and in y, and the two diagonals between them.
std::vector<std::pair<Vec2, Vec2>> farPairs(const OccupancyGrid& g, const Structure& s) {
  std::size_t widest = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (s.field.dist_m[i] > s.field.dist_m[widest]) widest = i;
  }
  const Vec2 hub = g.centre(g.cellOf(static_cast<int>(widest)));
  // The widest cell's free region (4-connected flood fill of free cells).
  std::vector<std::uint8_t> region(g.size(), 0);
  std::vector<int> stack{static_cast<int>(widest)};
  region[widest] = 1;
  while (!stack.empty()) {
    const Cell c = g.cellOf(stack.back());
    stack.pop_back();
    for (const Cell n : {Cell{c.x + 1, c.y}, Cell{c.x - 1, c.y}, Cell{c.x, c.y + 1}, Cell{c.x, c.y - 1}}) {
      if (g.blocked(n) || region[static_cast<std::size_t>(g.index(n))]) continue;
      region[static_cast<std::size_t>(g.index(n))] = 1;
      stack.push_back(g.index(n));
    }
  }
  Vec2 lo_x = hub, hi_x = hub, lo_y = hub, hi_y = hub;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (s.field.dist_m[i] < 0.5f || !region[i]) continue;
    const Vec2 p = g.centre(g.cellOf(static_cast<int>(i)));
    if (p.x() < lo_x.x()) lo_x = p;
    if (p.x() > hi_x.x()) hi_x = p;
    if (p.y() < lo_y.y()) lo_y = p;
    if (p.y() > hi_y.y()) hi_y = p;
  }
  return {{lo_x, hi_x}, {lo_y, hi_y}, {lo_x, hi_y}, {hi_x, lo_y}};
}

TEST(RealMaps, SocialPlanExistsWhereverTheShortestOneDoesAndC3RelaxationIsReported) {
  const fs::path maps = sharedDataDir() / "maps";
  std::error_code ec;
  if (sharedDataDir().empty() || !fs::exists(maps, ec)) GTEST_SKIP() << "shared data absent";
  int pairs = 0, relaxed = 0;
  for (const char* name : {"laas", "willow_garage", "hunav_cafe", "hunav_bookstore", "hunav_small_house"}) {
    const fs::path yaml = maps / name / "map.yaml";
    if (!fs::exists(yaml, ec)) continue;
    const OccupancyGrid g = loadRosMap(yaml);
    const Structure s = buildStructure(g);
    const RuleSet rules;
    SocialPlanner social(g, s, rules);
    ShortestPlanner shortest(g, s, rules.robot.radius_m, ShortestParams{.wall_margin_m = 0.0});
    for (const auto& [a, b] : farPairs(g, s)) {
      const PlanResult ref = shortest.plan({.start_M = a, .goal_M = b}, Deadline::never());
      if (!ref.ok()) continue;
      ++pairs;
      const PlanResult r = social.plan({.start_M = a, .goal_M = b}, Deadline::never());
      ASSERT_TRUE(r.ok()) << name << " " << a.transpose() << " -> " << b.transpose() << ": "
                          << (r.failures.empty() ? "" : r.failures.front().message);
      EXPECT_LT((r.path_M.back() - b).norm(), 0.2) << name;
      // Exact paths keep C.3: no crossed IBL shorter than d3. Approximate ones name C.3.
      int short_crossed = 0;
      for (const Crossing& c : r.crossings)
        short_crossed += s.ibls[static_cast<std::size_t>(c.ibl)].length_m < rules.d3();
      if (r.status == Status::kExact) {
        EXPECT_EQ(short_crossed, 0) << name;
        EXPECT_TRUE(r.relaxed_rules.empty()) << name;
      } else {
        EXPECT_EQ(r.relaxed_rules, std::vector<std::string>{"C3"}) << name;
        EXPECT_GT(short_crossed, 0) << name << ": relaxed, yet no narrow passage is crossed";
        ++relaxed;
      }
    }
  }
  if (pairs == 0) GTEST_SKIP() << "no real map found";
  RecordProperty("pairs", pairs);
  RecordProperty("relaxed", relaxed);
  std::printf("real maps: %d far-apart pairs, %d needed C.3 relaxed\n", pairs, relaxed);
}

}  // namespace
}  // namespace manava::navigation
