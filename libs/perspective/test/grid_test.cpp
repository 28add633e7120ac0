// Workspace grid and 3D DDA on hand-computed cases.
#include <gtest/gtest.h>

#include "manava/perspective/map_algebra.h"
#include "manava/perspective/workspace_grid.h"
#include "test_util.h"

namespace manava::perspective {
namespace {

const char* kOneBox = R"(
name: one-box
workspace: {min: [0, 0, 0], max: [1, 1, 1], cell: 0.1}
objects:
  - {id: block, type: furniture, shape: {box: [0.2, 0.2, 0.2]}, pose: {xyz: [0.5, 0.5, 0.1]}}
  - {id: coin, type: object, shape: {cylinder: {radius: 0.03, height: 0.02}}, pose: {xyz: [0.55, 0.55, 0.21]}}
)";

TEST(WorkspaceGrid, BoxOccupiesExactlyItsCellsAndTopIsSupport) {
  const world::Scene s = test::sceneFromText(kOneBox);
  const WorkspaceGrid g(s);
  EXPECT_EQ(g.dims(), (std::array<int, 3>{10, 10, 10}));
  const EntityId block = *s.findEntity("block");
  // The 0.2 m block spans x,y in [0.4, 0.6] and z in [0, 0.2]: cells 4..5 x 4..5 x 0..1 = 8 cells.
  EXPECT_EQ(g.cellsOf(block).count(), 8u);
  for (int k = 0; k < 2; ++k)
    for (int j = 4; j < 6; ++j)
      for (int i = 4; i < 6; ++i) EXPECT_TRUE(g.cellsOf(block).test(g.index(i, j, k)));
  // Support: the free layer above the top (k = 2) over the block footprint, owned by the block.
  const Bitset& sup = g.supportCellsOf(block);
  EXPECT_EQ(sup.count(), 4u);
  EXPECT_TRUE(sup.test(g.index(4, 4, 2)));
  EXPECT_EQ(g.supportOwner(g.index(5, 5, 2)), static_cast<std::int32_t>(block.value()));
  // The 2 cm coin lying on the block is kept although thinner than a cell, and owns its cell.
  const EntityId coin = *s.findEntity("coin");
  EXPECT_TRUE(g.cellsOf(coin).test(g.index(5, 5, 2)));
  EXPECT_EQ(g.owner(g.index(5, 5, 2)), static_cast<std::int32_t>(coin.value()));
}

TEST(WorkspaceGrid, UpdateEntityMovesItsCells) {
  world::Scene s = test::sceneFromText(kOneBox);
  WorkspaceGrid g(s);
  const EntityId coin = *s.findEntity("coin");
  s.setEntityPose(coin, makePose(Vec3(0.15, 0.15, 0.05)));
  const Bitset touched = g.updateEntity(s, coin);
  EXPECT_TRUE(touched.test(g.index(5, 5, 2)));
  EXPECT_TRUE(touched.test(g.index(1, 1, 0)));
  EXPECT_EQ(g.owner(g.index(5, 5, 2)), WorkspaceGrid::kFree);
  EXPECT_EQ(g.owner(g.index(1, 1, 0)), static_cast<std::int32_t>(coin.value()));
  EXPECT_EQ(WorkspaceGrid(s).owners(), g.owners());
}

TEST(MarchSegment, VisitsCellsInOrderAlongAnAxisAndADiagonal) {
  const world::Scene s = test::sceneFromText(kOneBox);
  const WorkspaceGrid g(s);
  std::vector<std::size_t> seen;
  marchSegment(g, Vec3(0.05, 0.05, 0.05), Vec3(1, 0, 0), 0.5, [&](std::size_t c, double) {
    seen.push_back(c);
    return true;
  });
  // From x = 0.05 to 0.55: cells 0..5 of row (j = 0, k = 0).
  ASSERT_EQ(seen.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(seen[i], g.index(static_cast<int>(i), 0, 0));
  // A 2D diagonal slightly above y = x crosses y first at each step: (0,0) (0,1) (1,1) (1,2) ...
  seen.clear();
  marchSegment(g, Vec3(0.05, 0.06, 0.05), Vec3(1, 1, 0).normalized(), 0.3, [&](std::size_t c, double) {
    seen.push_back(c);
    return true;
  });
  ASSERT_GE(seen.size(), 4u);
  EXPECT_EQ(seen[0], g.index(0, 0, 0));
  EXPECT_EQ(seen[1], g.index(0, 1, 0));
  EXPECT_EQ(seen[2], g.index(1, 1, 0));
  EXPECT_EQ(seen[3], g.index(1, 2, 0));
  // A segment starting outside is clipped to the box; one missing it visits nothing.
  seen.clear();
  marchSegment(g, Vec3(-1.0, 0.55, 0.55), Vec3(1, 0, 0), 1.25, [&](std::size_t c, double) {
    seen.push_back(c);
    return true;
  });
  ASSERT_EQ(seen.size(), 3u);  // x from 0 to 0.25
  EXPECT_EQ(seen[0], g.index(0, 5, 5));
  seen.clear();
  marchSegment(g, Vec3(-1.0, 2.0, 0.5), Vec3(1, 0, 0), 5, [&](std::size_t c, double) {
    seen.push_back(c);
    return true;
  });
  EXPECT_TRUE(seen.empty());
}

TEST(MapAlgebra, GrowBySphereAddsTheSixNeighboursAtOneCell) {
  const world::Scene s = test::sceneFromText(kOneBox);
  const WorkspaceGrid g(s);
  Bitset m(g.cellCount());
  m.set(g.index(5, 5, 5));
  EXPECT_EQ(growBySphere(m, g, 0.1).count(), 7u);
  EXPECT_EQ(onSupport(m, g).count(), 0u);
}

}  // namespace
}  // namespace manava::perspective
