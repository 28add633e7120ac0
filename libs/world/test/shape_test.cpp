#include "manava/world/shape.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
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

// The PLY check reads the whole file before Assimp does (issue 10, stop 10 fuzz findings): files
// that real exporters write must still load (comments, obj_info, CRLF, extra properties, big
// endian), and each malformed shape is refused with its line, before Assimp can loop, read past the
// body, leak or abort. The expectations are the literal messages, not the checker's own output.
TEST(Shape, PlyFilesAreCheckedAgainstTheirHeaderBeforeAssimp) {
  const auto dir = std::filesystem::temp_directory_path() / ("manava_ply_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    return dir / name;
  };
  const std::string vertex3 = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string face1 = "element face 1\nproperty list uchar int vertex_indices\n";
  const std::string body = "0 0 0\n1 0 0\n0 2 0\n3 0 1 2\n";
  // Sound files: one triangle of 1 m x 2 m each time.
  std::string crlf = "ply\nformat ascii 1.0\n" + vertex3 + face1 + "end_header\n" + body;
  for (std::size_t at = crlf.find('\n'); at != std::string::npos; at = crlf.find('\n', at + 2)) crlf.insert(at, "\r");
  std::string big = "ply\nformat binary_big_endian 1.0\ncomment written by hand\n" + vertex3 + face1 + "end_header\n";
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 2.f, 0.f}) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    for (int b = 3; b >= 0; --b) big += static_cast<char>((u >> (8 * b)) & 0xff);
  }
  big += '\3';
  for (int i : {0, 1, 2}) big += std::string{'\0', '\0', '\0', static_cast<char>(i)};
  const std::string sound[] = {
      "ply\nformat ascii 1.0\ncomment by hand\nobj_info none\n" + vertex3 + face1 + "end_header\n" + body,
      crlf,
      big,
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0 255\n1 0 0 0\n0 2 0 7\n3 0 1 2\n",
  };
  for (std::size_t k = 0; k < std::size(sound); ++k) {
    const auto m = loadMesh(write("sound" + std::to_string(k) + ".ply", sound[k]), Vec3::Ones());
    EXPECT_EQ(m->triangles.size(), 1u) << k;
    EXPECT_NEAR(m->bounds().size().y(), 2.0, 1e-6) << k;
  }
  const std::pair<std::string, std::string> refused[] = {
      {"ply\nformat ascii 1.0\nelement", "header line 3: 'element' (an element takes a name and a count)"},
      {"ply\nformat ascii 1.0\n" + vertex3, "a PLY header without 'end_header'"},
      {"ply\nformat ascii 1.0\n" + vertex3 + "element face 1\nproperty list uchar i*t vertex_indices\nend_header\n" +
           body,
       "header line 8: property type 'i*t' (PLY knows char ... double)"},
      {"ply\nformat ascii 1.0\n" + vertex3 + "element face 1\nproperty list float int vertex_indices\nend_header\n" +
           body,
       "header line 8: list count type 'float'"},
      {"ply\nformat ascii 1.0\nelemnt vertex 3\n", "header line 3: 'elemnt vertex 3'"},
      {"ply\n" + vertex3 + "format ascii 1.0\nend_header\n",
       "header line 2: an 'element' line before the 'format' line"},
      {"ply\nformat ascii 1.0\n" + vertex3 + face1 + "end_header\n0 0 0\n1 0 x\n0 2 0\n3 0 1 2\n",
       "line 11: 'x' where a float value of property 'z' should be"},
      {"ply\nformat ascii 1.0\n" + vertex3 + face1 + "end_header\n0 0 0\n1 0 0\n0 2 0\n3 0 1\n",
       "line 13: element 'face' instance 1 of 1 has 2 values left where property 'vertex_indices' needs 3"},
      {"ply\nformat ascii 1.0\n" + vertex3 + face1 + "end_header\n0 0 0\n1 0 0\n0 2 0\n2 0 1\n",
       "line 13: element 'face' instance 1 of 1 with 2 corners (a face has at least 3)"},
      {"ply\nformat binary_little_endian 1.0\n" + vertex3 + face1 + "end_header\n" + std::string(36, '\0') + "\x04" +
           std::string(12, '\0'),
       "the body ends inside element 'face' instance 1 of 1 (list 'vertex_indices' of 4 values)"},
  };
  for (const auto& [bytes, message] : refused) {
    try {
      loadMesh(write("refused.ply", bytes), Vec3::Ones());
      ADD_FAILURE() << "loaded: " << message;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace manava::world
