// Shapes: tessellation, bounds, convex hulls (Qhull) and mesh loading (Assimp).
#include "manava/world/shape.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdio>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "manava/core/error.h"
#include "manava/core/file_checks.h"
#include "manava/core/file_io.h"
#include "manava/world/limits.h"
#include "mesh_header.h"

namespace manava::world {

namespace {
template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

void addQuad(TriMesh& m, int a, int b, int c, int d) {
  m.triangles.emplace_back(a, b, c);
  m.triangles.emplace_back(a, c, d);
}

TriMesh boxMesh(const Vec3& size) {
  TriMesh m;
  const Vec3f h = (0.5 * size).cast<float>();
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  // Outward-facing quads (counter-clockwise seen from outside).
  addQuad(m, 0, 2, 3, 1);  // -z
  addQuad(m, 4, 5, 7, 6);  // +z
  addQuad(m, 0, 1, 5, 4);  // -y
  addQuad(m, 2, 6, 7, 3);  // +y
  addQuad(m, 0, 4, 6, 2);  // -x
  addQuad(m, 1, 3, 7, 5);  // +x
  return m;
}

TriMesh cylinderMesh(double r, double height, int n) {
  TriMesh m;
  const float hz = static_cast<float>(0.5 * height);
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    const float x = static_cast<float>(r * std::cos(a)), y = static_cast<float>(r * std::sin(a));
    m.vertices.emplace_back(x, y, -hz);
    m.vertices.emplace_back(x, y, hz);
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.f, 0.f, -hz);
  m.vertices.emplace_back(0.f, 0.f, hz);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    addQuad(m, 2 * i, 2 * j, 2 * j + 1, 2 * i + 1);
    m.triangles.emplace_back(bottom, 2 * j, 2 * i);
    m.triangles.emplace_back(bottom + 1, 2 * i + 1, 2 * j + 1);
  }
  return m;
}

TriMesh sphereMesh(double r, int n) {
  TriMesh m;
  const int rings = std::max(4, n / 2);
  for (int i = 0; i <= rings; ++i) {
    const double th = kPi * i / rings;
    for (int j = 0; j < n; ++j) {
      const double ph = 2.0 * kPi * j / n;
      m.vertices.emplace_back(static_cast<float>(r * std::sin(th) * std::cos(ph)),
                              static_cast<float>(r * std::sin(th) * std::sin(ph)),
                              static_cast<float>(r * std::cos(th)));
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * n + j, b = i * n + (j + 1) % n, c = (i + 1) * n + (j + 1) % n, d = (i + 1) * n + j;
      addQuad(m, a, d, c, b);
    }
  return m;
}
}  // namespace

Aabb TriMesh::bounds() const {
  Aabb b;
  for (const auto& v : vertices) b.extend(v.cast<double>());
  return b;
}

const char* shapeKind(const Shape& s) {
  return std::visit(Overloaded{[](const Box&) { return "box"; }, [](const Cylinder&) { return "cylinder"; },
                               [](const Sphere&) { return "sphere"; }, [](const MeshShape&) { return "mesh"; }},
                    s);
}

TriMesh tessellate(const Shape& s, int segments) {
  return std::visit(Overloaded{[](const Box& b) { return boxMesh(b.size); },
                               [&](const Cylinder& c) { return cylinderMesh(c.radius, c.height, segments); },
                               [&](const Sphere& sp) { return sphereMesh(sp.radius, segments); },
                               [](const MeshShape& m) { return m.mesh ? *m.mesh : TriMesh{}; }},
                    s);
}

Aabb shapeAabb(const Shape& s, const Pose& X_WS) {
  // Half extents of a box rotated by R are |R| * h (exact); cylinders are bounded per axis exactly
  // by the disc extents plus the axis; meshes from their transformed vertices.
  const Mat3 R = X_WS.linear();
  const Vec3 t = X_WS.translation();
  Vec3 half;
  if (const auto* b = std::get_if<Box>(&s)) {
    half = R.cwiseAbs() * (0.5 * b->size);
  } else if (const auto* c = std::get_if<Cylinder>(&s)) {
    const Vec3 axis = R.col(2);
    for (int i = 0; i < 3; ++i)
      half[i] = std::abs(axis[i]) * 0.5 * c->height + c->radius * std::sqrt(std::max(0.0, 1.0 - axis[i] * axis[i]));
  } else if (const auto* sp = std::get_if<Sphere>(&s)) {
    half = Vec3::Constant(sp->radius);
  } else {
    Aabb out;
    const auto& m = std::get<MeshShape>(s);
    if (m.mesh)
      for (const auto& v : m.mesh->vertices) out.extend(X_WS * v.cast<double>());
    return out;
  }
  Aabb out;
  out.min = t - half;
  out.max = t + half;
  return out;
}

TriMesh convexHull(const std::vector<Vec3f>& points) {
  TriMesh out;
  if (points.size() < 4) return out;
  std::vector<coordT> coords;
  coords.reserve(points.size() * 3);
  for (const auto& p : points) {
    coords.push_back(p.x());
    coords.push_back(p.y());
    coords.push_back(p.z());
  }
  for (const auto& p : points)
    if (!p.allFinite() || p.cwiseAbs().maxCoeff() > 1e6f) return out;  // Qhull's precision model breaks down
  // Qhull reports precision problems and errors on its error stream (dozens of lines asking for a
  // bug report); a failed hull is an empty mesh here, so its messages go to a sink.
  static FILE* const sink = [] {
    FILE* f = std::fopen("/dev/null", "w");
    return f ? f : std::tmpfile();
  }();
  qhT qh_storage;
  qhT* qh = &qh_storage;
  QHULL_LIB_CHECK
  qh_zero(qh, sink);
  char options[] = "qhull Qt Q14";  // Qt: triangulated output
  const int rc = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, options, nullptr, sink);
  if (rc == 0) {
    // Qhull's vertex ids are its own; map them to compact indices.
    std::vector<int> remap(static_cast<std::size_t>(qh->vertex_id) + 1, -1);
    vertexT* vertex;
    vertexT** vertexp;
    FORALLvertices {
      remap[vertex->id] = static_cast<int>(out.vertices.size());
      out.vertices.emplace_back(static_cast<float>(vertex->point[0]), static_cast<float>(vertex->point[1]),
                                static_cast<float>(vertex->point[2]));
    }
    facetT* facet;
    FORALLfacets {
      int idx[3];
      int k = 0;
      FOREACHvertex_(facet->vertices) {
        if (k < 3) idx[k] = remap[vertex->id];
        ++k;
      }
      if (k != 3) continue;
      // Qhull orders facet vertices by 'toporient'; flip to keep normals outward.
      if (facet->toporient) std::swap(idx[1], idx[2]);
      out.triangles.emplace_back(idx[0], idx[1], idx[2]);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return out;
}

std::shared_ptr<const TriMesh> loadMesh(const std::filesystem::path& path, const Vec3& scale) {
  const std::string file = path.string();
  auto refuse = [&](const std::string& expected, const std::string& got) {
    throw InputError(InputIssue{{file, 0, 0}, "", expected, got});
  };
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(scale[a]) || !(scale[a] > 0.0) || scale[a] > kMaxCoordinate_m)
      refuse(fmt::format("a mesh scale in (0, {:g}]", kMaxCoordinate_m), fmt::format("{:g}", scale[a]));
  // Assimp reads the file itself: refuse what readTextFile would (folders, devices, huge files).
  const std::string kind = describeFileKind(path);
  if (kind != "a regular file") refuse("a mesh file (OBJ, STL, DAE, ...)", kind);
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > kMaxInputFileBytes)
    refuse("a mesh file of at most " + std::to_string(kMaxInputFileBytes) + " bytes", std::to_string(bytes) + " bytes");
  if (!ec) {
    if (auto problem = detail::meshHeaderMismatch(path, bytes)) refuse(problem->expected, problem->got);
  }
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(file, aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                                     aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (!scene || !scene->mRootNode) {
    const std::string why = importer.GetErrorString();
    refuse("a readable mesh file (OBJ, STL, DAE, ...)",
           why.empty() ? "a file no mesh importer recognises" : "a file Assimp cannot read: " + why);
  }
  auto mesh = std::make_shared<TriMesh>();
  std::size_t triangles = 0;
  for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) triangles += scene->mMeshes[mi]->mNumFaces;
  if (triangles > kMaxMeshTriangles)
    refuse("a mesh of at most " + std::to_string(kMaxMeshTriangles) + " triangles", std::to_string(triangles));
  for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) {
    const aiMesh* am = scene->mMeshes[mi];
    const int base = static_cast<int>(mesh->vertices.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      // Checked in double before the float cast: a NaN, an infinity or a vertex that scaling puts
      // kilometres away would make every grid and ray test downstream meaningless or unbounded.
      const Vec3 q(double(p.x) * scale.x(), double(p.y) * scale.y(), double(p.z) * scale.z());
      if (!q.allFinite() || q.cwiseAbs().maxCoeff() > kMaxCoordinate_m) {
        refuse(fmt::format("vertices within {:g} m of the origin after scaling", kMaxCoordinate_m),
               fmt::format("vertex {} of mesh {} at ({:g}, {:g}, {:g}) x scale ({:g}, {:g}, {:g})", v, mi, p.x, p.y,
                           p.z, scale.x(), scale.y(), scale.z()));
      }
      mesh->vertices.emplace_back(q.cast<float>());
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;
      bool in_range = true;
      for (unsigned k = 0; k < 3; ++k) in_range = in_range && face.mIndices[k] < am->mNumVertices;
      if (!in_range) refuse("faces indexing existing vertices", fmt::format("face {} of mesh {}", f, mi));
      mesh->triangles.emplace_back(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                   base + static_cast<int>(face.mIndices[2]));
    }
  }
  if (mesh->triangles.empty()) refuse("a mesh with at least one triangle", "a file with no triangles");
  return mesh;
}

}  // namespace manava::world
