// Objects far larger than the workspace (a floor, a 100 m typo, a kilometre-wide mesh) are sampled
// only where they meet the workspace: the grid costs about the workspace, and its cells are
// checked against an exact point-in-shape test at the cell centres.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "manava/perspective/workspace_grid.h"
#include "test_util.h"

namespace manava::perspective {
namespace {

const char* kHeader = "name: huge\nworkspace: {min: [0, 0, 0], max: [1, 1, 1], cell: 0.05}\nobjects:\n";

double secondsToBuild(const world::Scene& s, std::unique_ptr<WorkspaceGrid>& g) {
  const auto t0 = std::chrono::steady_clock::now();
  g = std::make_unique<WorkspaceGrid>(s);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Cells whose centre is inside the shape must be marked; marked cells must come within one cell
/// diagonal of it. `inside(p)` and `distance(p)` are the exact tests in world coordinates.
template <class Inside, class Distance>
void expectCellsMatch(const WorkspaceGrid& g, const Bitset& cells, Inside inside, Distance distance) {
  const double diag = std::sqrt(3.0) * 0.05;
  std::size_t centre_inside = 0;
  for (std::size_t c = 0; c < g.cellCount(); ++c) {
    const Vec3 p = g.center(c);
    if (inside(p)) {
      ++centre_inside;
      EXPECT_TRUE(cells.test(c)) << "cell " << c << " centre " << p.transpose() << " is inside but not marked";
    }
    if (cells.test(c)) EXPECT_LE(distance(p), diag) << "cell " << c << " marked far from the shape";
  }
  EXPECT_GT(centre_inside, 0u);
}

TEST(HugeObjects, AKilometreFloorCostsTheWorkspaceAndMatchesTheExactCells) {
  const world::Scene s = test::sceneFromText(std::string(kHeader) +
                                             "  - {id: floor, type: furniture, shape: {box: [1000, 1000, 0.3]}, pose: "
                                             "{xyz: [0, 0, 0.15], rpy: [0, 0, 30]}}\n");
  std::unique_ptr<WorkspaceGrid> g;
  EXPECT_LT(secondsToBuild(s, g), 5.0);
  const Pose X_WB = s.entities()[0].X_WE;
  const Vec3 h(500, 500, 0.15);
  auto local = [&](const Vec3& p) { return Vec3(X_WB.inverse() * p); };
  expectCellsMatch(
      *g, g->cellsOf(EntityId(0)), [&](const Vec3& p) { return (local(p).cwiseAbs().array() < h.array()).all(); },
      [&](const Vec3& p) { return (local(p).cwiseAbs() - h).cwiseMax(0.0).norm(); });
  // Every column of the workspace has the floor's layers, and its top is a support.
  EXPECT_EQ(g->cellsOf(EntityId(0)).count(), 20u * 20u * 6u);
  EXPECT_EQ(g->supportCellsOf(EntityId(0)).count(), 20u * 20u);
}

TEST(HugeObjects, AHugeCylinderIsClippedWithItsRim) {
  // Radius 500 m, axis at x = 500.5: the curved side crosses the workspace at x = 0.5.
  const world::Scene s = test::sceneFromText(std::string(kHeader) +
                                             "  - {id: drum, type: furniture, shape: {cylinder: {radius: 500, height: "
                                             "0.4}}, pose: {xyz: [500.5, 0.5, 0.5]}}\n");
  std::unique_ptr<WorkspaceGrid> g;
  EXPECT_LT(secondsToBuild(s, g), 5.0);
  const Vec3 axis(500.5, 0.5, 0.5);
  auto radial = [&](const Vec3& p) { return std::hypot(p.x() - axis.x(), p.y() - axis.y()); };
  expectCellsMatch(
      *g, g->cellsOf(EntityId(0)), [&](const Vec3& p) { return radial(p) < 500.0 && std::abs(p.z() - axis.z()) < 0.2; },
      [&](const Vec3& p) {
        return std::hypot(std::max(0.0, radial(p) - 500.0), std::max(0.0, std::abs(p.z() - axis.z()) - 0.2));
      });
}

TEST(HugeObjects, AKilometreWideMeshIsSampledOnlyInsideTheWorkspace) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("manava-huge-mesh-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  // Two triangles: a 1800 m square at z = 0.22 (inside layer k = 4).
  std::ofstream(dir / "sheet.obj") << "v -900 -900 0\nv 900 -900 0\nv 900 900 0\nv -900 900 0\nf 1 2 3\nf 1 3 4\n";
  const world::Scene s = world::parseScene(
      std::string(kHeader) +
          "  - {id: sheet, type: furniture, shape: {mesh: {file: sheet.obj}}, pose: {xyz: [0, 0, 0.22]}}\n",
      "test.yaml", dir);
  std::unique_ptr<WorkspaceGrid> g;
  EXPECT_LT(secondsToBuild(s, g), 5.0);
  const Bitset& cells = g->cellsOf(EntityId(0));
  EXPECT_EQ(cells.count(), 400u);
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) EXPECT_TRUE(cells.test(g->index(i, j, 4)));
  std::filesystem::remove_all(dir);
}

TEST(HugeObjects, ObjectsInsideTheWorkspaceAreSampledAsBefore) {
  // The clip only cuts what lies outside: a box fully inside keeps exactly its cells.
  const world::Scene s =
      test::sceneFromText(std::string(kHeader) +
                          "  - {id: b, type: object, shape: {box: [0.2, 0.2, 0.2]}, pose: {xyz: [0.5, 0.5, 0.1]}}\n");
  const WorkspaceGrid g(s);
  EXPECT_EQ(g.cellsOf(EntityId(0)).count(), 4u * 4u * 4u);
}

}  // namespace
}  // namespace manava::perspective
