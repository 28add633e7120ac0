// Geometric shapes of entities and links: primitives, triangle meshes, their bounds and hulls.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "manava/core/math.h"

namespace manava::world {

/// Box with full side lengths `size` (m), centred on its frame.
struct Box {
  Vec3 size = Vec3::Ones();
};
/// Cylinder of `radius` (m) and `height` (m) along its frame's z axis, centred on its frame.
struct Cylinder {
  double radius = 0.0;
  double height = 0.0;
};
/// Sphere of `radius` (m) centred on its frame.
struct Sphere {
  double radius = 0.0;
};

/// Indexed triangle mesh in its own frame (m).
struct TriMesh {
  std::vector<Vec3f> vertices;
  std::vector<Eigen::Vector3i> triangles;
  Aabb bounds() const;
};

/// A mesh loaded from a file (already scaled), shared because meshes are large and immutable.
struct MeshShape {
  std::shared_ptr<const TriMesh> mesh;
  std::string source;  ///< file it came from, for messages and JSON
};

using Shape = std::variant<Box, Cylinder, Sphere, MeshShape>;

/// "box", "cylinder", "sphere" or "mesh".
const char* shapeKind(const Shape& s);

/// Triangles approximating `s` in its own frame. Curved shapes use `segments` around the axis.
TriMesh tessellate(const Shape& s, int segments = 24);

/// World-frame bounds of `s` placed at X_WS (exact for primitives, from vertices for meshes).
Aabb shapeAabb(const Shape& s, const Pose& X_WS);

/// Convex hull of a vertex set (Qhull), as a triangle mesh. Degenerate input gives an empty mesh.
TriMesh convexHull(const std::vector<Vec3f>& points);

/// Loads a mesh file (OBJ, STL, DAE, … through Assimp), merges all its meshes and scales it.
/// @throws InputError naming the file when it cannot be read, holds no triangles, more than
/// kMaxMeshTriangles, or a vertex that is not finite or beyond kMaxCoordinate_m once scaled
/// (limits.h).
std::shared_ptr<const TriMesh> loadMesh(const std::filesystem::path& path, const Vec3& scale);

}  // namespace manava::world
