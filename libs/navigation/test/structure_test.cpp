#include "manava/navigation/structure.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace manava::navigation
