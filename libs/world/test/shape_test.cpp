#include "manava/world/shape.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "manava/core/error.h"
#include "manava_build_paths.h"  // MANAVA_DATA_DIR and friends (generated)

namespace manava::world {
namespace {

TEST(Shape, RotatedBoxAabbIsExact) {
  // A 2 x 1 x 1 box turned 90 degrees about z spans 1 in x and 2 in y.
  const Aabb b = shapeAabb(Box{Vec3(2, 1, 1)}, makePose(Vec3(1, 0, 0), Vec3(0, 0, deg2rad(90))));
  EXPECT_NEAR(b.min.x(), 0.5, 1e-12);
  EXPECT_NEAR(b.max.x(), 1.5, 1e-12);
  EXPECT_NEAR(b.min.y(), -1.0, 1e-12);
  EXPECT_NEAR(b.max.y(), 1.0, 1e-12);
}

TEST(Shape, LyingCylinderAabb) {
  // Axis along x after a 90 degree pitch: length 1 in x, diameter 0.2 in y and z.
  const Aabb b = shapeAabb(Cylinder{0.1, 1.0}, makePose(Vec3::Zero(), Vec3(0, deg2rad(90), 0)));
  EXPECT_NEAR(b.size().x(), 1.0, 1e-9);
  EXPECT_NEAR(b.size().y(), 0.2, 1e-9);
  EXPECT_NEAR(b.size().z(), 0.2, 1e-9);
}

TEST(Shape, TessellationStaysInsideBounds) {
  for (const Shape& s : {Shape{Box{Vec3(0.3, 0.2, 0.1)}}, Shape{Cylinder{0.05, 0.2}}, Shape{Sphere{0.1}}}) {
    const TriMesh m = tessellate(s, 16);
    ASSERT_FALSE(m.triangles.empty());
    const Aabb exact = shapeAabb(s, Pose::Identity());
    const Aabb mb = m.bounds();
    EXPECT_TRUE((mb.min.array() >= exact.min.array() - 1e-6).all()) << shapeKind(s);
    EXPECT_TRUE((mb.max.array() <= exact.max.array() + 1e-6).all()) << shapeKind(s);
  }
}

TEST(Shape, ConvexHullOfCubeCornersAndInteriorPoints) {
  std::vector<Vec3f> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back((i & 1) ? 1.f : 0.f, (i & 2) ? 1.f : 0.f, (i & 4) ? 1.f : 0.f);
  pts.emplace_back(0.5f, 0.5f, 0.5f);
  pts.emplace_back(0.2f, 0.7f, 0.4f);
  const TriMesh hull = convexHull(pts);
  EXPECT_EQ(hull.vertices.size(), 8u);    // interior points dropped
  EXPECT_EQ(hull.triangles.size(), 12u);  // 6 faces, 2 triangles each
}

TEST(Shape, MeshLoadsWithScale) {
  const auto m = loadMesh(MANAVA_DATA_DIR "/meshes/trashbin.obj", Vec3(2, 2, 1));
  const Aabb b = m->bounds();
  EXPECT_NEAR(b.size().x(), 0.6, 1e-4);  // radius 0.15 scaled by 2
  EXPECT_NEAR(b.size().z(), 0.35, 1e-4);
}

TEST(Shape, UnreadableMeshNamesTheFile) {
  try {
    loadMesh("/nonexistent/thing.obj", Vec3::Ones());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/thing.obj"), std::string::npos);
  }
}

// The declared-size check before Assimp (a fuzz finding) must pass files whose counts fit exactly:
// one triangle as ASCII PLY, binary PLY (3 x 12 vertex bytes + 13 face bytes) and OFF.
TEST(Shape, PlyAndOffWithExactSizesLoad) {
  const auto dir = std::filesystem::temp_directory_path() / ("manava_shape_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string header =
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  std::ofstream(dir / "a.ply") << "ply\nformat ascii 1.0\n" << header << "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  {
    std::ofstream bin(dir / "b.ply", std::ios::binary);
    bin << "ply\nformat binary_little_endian 1.0\n" << header;
    const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    bin.write(reinterpret_cast<const char*>(v), sizeof v);
    const unsigned char n = 3;
    const std::int32_t f[3] = {0, 1, 2};
    bin.write(reinterpret_cast<const char*>(&n), 1);
    bin.write(reinterpret_cast<const char*>(f), sizeof f);
  }
  std::ofstream(dir / "c.off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  for (const char* name : {"a.ply", "b.ply", "c.off"}) {
    const auto m = loadMesh(dir / name, Vec3::Ones());
    EXPECT_EQ(m->triangles.size(), 1u) << name;
    EXPECT_NEAR(m->bounds().size().x(), 1.0, 1e-6) << name;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace manava::world
