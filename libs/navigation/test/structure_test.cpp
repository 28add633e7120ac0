#include "manava/navigation/structure.h"

#include <gtest/gtest.h>

#include "manava/core/random.h"

namespace manava::navigation {
namespace {

/// A straight corridor 2 m wide along x, walls 1 cell thick, 10 m long.
OccupancyGrid corridor() {
  OccupancyGrid g(220, 60, 0.05);
  g.fillRect({0, 0}, {11, 0.5}, CellState::kOccupied);
  g.fillRect({0, 2.5}, {11, 3.0}, CellState::kOccupied);
  return g;
}

TEST(Structure, DistanceFieldMatchesHandComputedCorridor) {
  const OccupancyGrid g = corridor();
  const DistanceField f = computeDistanceField(g);
  // Cell centre at y = 1.525 m: nearest wall cells have centres at y = 0.475 and 2.525.
  const Cell c = g.cellAt({5.0, 1.52});
  EXPECT_NEAR(f.dist_m[static_cast<std::size_t>(g.index(c))], 1.0, 0.051);
}

TEST(Structure, CorridorHasParallelIblsOfItsWidthLabelledCorridor) {
  const OccupancyGrid g = corridor();
  const Structure s = buildStructure(g);
  int corridor_ibls = 0;
  for (const Ibl& l : s.ibls) {
    if (l.mid_M.x() < 1.5 || l.mid_M.x() > 9.5) continue;  // away from the open ends
    EXPECT_NEAR(l.length_m, 2.0, 0.11);
    EXPECT_NEAR(std::abs((l.p2_M - l.p1_M).normalized().y()), 1.0, 0.02);
    if (l.kind == IblKind::kCorridor) ++corridor_ibls;
  }
  EXPECT_GE(corridor_ibls, 8);
}

TEST(Structure, VoronoiRunsAlongTheCorridorMiddle) {
  const OccupancyGrid g = corridor();
  const Structure s = buildStructure(g);
  for (int x = 40; x < 180; x += 10) {
    bool found = false;
    for (int y = 0; y < g.height(); ++y) {
      if (s.voronoi[static_cast<std::size_t>(g.index({x, y}))]) {
        EXPECT_NEAR(g.centre({x, y}).y(), 1.5, 0.1);
        found = true;
      }
    }
    EXPECT_TRUE(found) << "x=" << x;
  }
}

TEST(Structure, LocalUpdateEqualsFullRecompute) {
  OccupancyGrid g(120, 80, 0.05);
  g.fillRect({0, 0}, {6, 0.2}, CellState::kOccupied);
  g.fillRect({0, 3.8}, {6, 4}, CellState::kOccupied);
  Structure s = buildStructure(g);
  std::vector<Cell> added;
  for (int y = 30; y < 40; ++y) {
    for (int x = 50; x < 58; ++x) {
      g.set({x, y}, CellState::kOccupied);
      added.push_back({x, y});
    }
  }
  const CellWindow win = updateStructureLocal(s, g, added);
  EXPECT_FALSE(win.empty());
  const Structure full = buildStructure(g);
  for (std::size_t i = 0; i < g.size(); ++i) EXPECT_NEAR(s.field.dist_m[i], full.field.dist_m[i], 1e-6);
  // The new obstacle splits the corridor: IBLs now exist between it and the walls.
  int near_obstacle = 0;
  for (const Ibl& l : s.ibls) near_obstacle += (l.mid_M - Vec2(2.7, 1.75)).norm() < 2.0 && l.length_m < 1.8;
  EXPECT_GT(near_obstacle, 0);
}

TEST(Structure, DoorBetweenTwoRoomsIsLabelledDoor) {
  OccupancyGrid g(200, 120, 0.05);
  g.fillRect({4.9, 0}, {5.1, 6}, CellState::kOccupied);
  g.fillRect({4.9, 2.5}, {5.1, 3.5}, CellState::kFree);  // a 1 m opening
  const Structure s = buildStructure(g);
  bool door = false;
  for (const Ibl& l : s.ibls) {
    if ((l.mid_M - Vec2(5.0, 3.0)).norm() < 0.3) {
      EXPECT_NEAR(l.length_m, 1.0, 0.11);
      door = door || l.kind == IblKind::kDoor;
      EXPECT_TRUE(l.p1_convex_corner);
      EXPECT_TRUE(l.p2_convex_corner);
    }
  }
  EXPECT_TRUE(door);
}

/// A random room: walls around, rectangles and discs of obstacles, some unknown cells.
OccupancyGrid randomMap(Rng& rng, int w, int h) {
  OccupancyGrid g(w, h, 0.05);
  for (int x = 0; x < w; ++x) g.set({x, 0}, CellState::kOccupied), g.set({x, h - 1}, CellState::kOccupied);
  for (int y = 0; y < h; ++y) g.set({0, y}, CellState::kOccupied), g.set({w - 1, y}, CellState::kOccupied);
  const int n = rng.uniformInt(2, 8);
  for (int i = 0; i < n; ++i) {
    const Vec2 a(rng.uniform(0, w * 0.05), rng.uniform(0, h * 0.05));
    if (rng.bernoulli(0.5)) {
      g.fillRect(a, a + Vec2(rng.uniform(0.05, 1.5), rng.uniform(0.05, 1.5)),
                 rng.bernoulli(0.8) ? CellState::kOccupied : CellState::kUnknown);
    } else {
      g.fillDisc(a, rng.uniform(0.05, 0.6), CellState::kOccupied);
    }
  }
  return g;
}

/// Brute force: the nearest blocked cell centre of every cell by scanning all of them.
std::vector<double> bruteForceDistance(const OccupancyGrid& g) {
  std::vector<Cell> blocked;
  for (int i = 0; i < static_cast<int>(g.size()); ++i)
    if (g.at(i) != CellState::kFree) blocked.push_back(g.cellOf(i));
  std::vector<double> d(g.size(), std::numeric_limits<double>::infinity());
  for (int i = 0; i < static_cast<int>(g.size()); ++i) {
    const Cell c = g.cellOf(i);
    for (const Cell& b : blocked) {
      const double dx = c.x - b.x, dy = c.y - b.y;
      d[static_cast<std::size_t>(i)] = std::min(d[static_cast<std::size_t>(i)], std::hypot(dx, dy) * g.resolution());
    }
  }
  return d;
}

TEST(Structure, DistanceFieldIsExactAgainstBruteForceOnRandomMaps) {
  Rng rng(16);
  for (int trial = 0; trial < 12; ++trial) {
    const OccupancyGrid g = randomMap(rng, rng.uniformInt(8, 60), rng.uniformInt(8, 60));
    const DistanceField f = computeDistanceField(g);
    const std::vector<double> ref = bruteForceDistance(g);
    for (std::size_t i = 0; i < g.size(); ++i) {
      ASSERT_NEAR(f.dist_m[i], ref[i], 1e-5) << "trial " << trial << " cell " << i;
      // The site is a blocked cell at exactly that distance.
      const Cell c = g.cellOf(static_cast<int>(i));
      const Cell s = g.cellOf(f.site[i]);
      ASSERT_NE(g.at(f.site[i]), CellState::kFree);
      ASSERT_NEAR(std::hypot(c.x - s.x, c.y - s.y) * g.resolution(), ref[i], 1e-5);
    }
  }
  // No blocked cell at all: infinite distance, no site.
  const DistanceField open = computeDistanceField(OccupancyGrid(5, 4, 0.05));
  for (std::size_t i = 0; i < open.dist_m.size(); ++i) {
    EXPECT_TRUE(std::isinf(open.dist_m[i]));
    EXPECT_EQ(open.site[i], -1);
  }
}

void expectSameStructure(const Structure& a, const Structure& b, const std::string& what) {
  ASSERT_EQ(a.field.dist_m, b.field.dist_m) << what;
  ASSERT_EQ(a.field.site, b.field.site) << what;
  ASSERT_EQ(a.field.column_row, b.field.column_row) << what;
  ASSERT_EQ(a.voronoi, b.voronoi) << what;
  ASSERT_EQ(a.interesting, b.interesting) << what;
  ASSERT_EQ(a.ibl_at, b.ibl_at) << what;
  ASSERT_EQ(a.coarse.block, b.coarse.block) << what;
  ASSERT_EQ(a.coarse.max_clearance_m, b.coarse.max_clearance_m) << what;
  ASSERT_EQ(a.ibls.size(), b.ibls.size()) << what;
  for (std::size_t i = 0; i < a.ibls.size(); ++i) {
    const Ibl& x = a.ibls[i];
    const Ibl& y = b.ibls[i];
    ASSERT_EQ(x.p1_M, y.p1_M) << what << " ibl " << i;
    ASSERT_EQ(x.p2_M, y.p2_M) << what << " ibl " << i;
    ASSERT_EQ(x.length_m, y.length_m) << what << " ibl " << i;
    ASSERT_EQ(x.kind, y.kind) << what << " ibl " << i;
    ASSERT_EQ(x.component, y.component) << what << " ibl " << i;
    ASSERT_EQ(x.p1_convex_corner, y.p1_convex_corner) << what << " ibl " << i;
    ASSERT_EQ(x.p2_convex_corner, y.p2_convex_corner) << what << " ibl " << i;
  }
}

TEST(Structure, IncrementalUpdateEqualsFullRebuildAfterRandomEdits) {
  Rng rng(1616);
  for (int trial = 0; trial < 6; ++trial) {
    OccupancyGrid g = randomMap(rng, rng.uniformInt(60, 140), rng.uniformInt(60, 140));
    Structure s = buildStructure(g);
    for (int edit = 0; edit < 5; ++edit) {
      // A random window set to one state: adds, removes or replaces obstacles.
      const Cell lo{rng.uniformInt(0, g.width() - 1), rng.uniformInt(0, g.height() - 1)};
      const Cell hi{std::min(g.width() - 1, lo.x + rng.uniformInt(0, 25)),
                    std::min(g.height() - 1, lo.y + rng.uniformInt(0, 25))};
      const int pick = rng.uniformInt(0, 2);
      const CellState st = pick == 0 ? CellState::kFree : (pick == 1 ? CellState::kOccupied : CellState::kUnknown);
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) g.set({x, y}, st);
      const std::uint64_t before = s.revision;
      updateStructure(s, g, {lo, hi});
      EXPECT_NE(s.revision, before);
      expectSameStructure(s, buildStructure(g), "trial " + std::to_string(trial) + " edit " + std::to_string(edit));
    }
  }
}

TEST(Structure, BuildIsDeterministic) {
  Rng rng(3);
  const OccupancyGrid g = randomMap(rng, 120, 90);
  expectSameStructure(buildStructure(g), buildStructure(g), "two builds");
}

}  // namespace
}  // namespace manava::navigation
